#include "robot/app/robot_msg.h"

#include <cmath>

namespace legged::robot {

namespace {

// Image mode: the YUV bytes must fill exactly width x height pixels of a
// size the camera can have (the IDL's bound is 176x120).
bool camera_image_from(const legged::msg::CameraFrame& cam, CameraImage* out, std::string* why) {
  const int w = cam.width_px(), h = cam.height_px();
  if (w < 1 || h < 1 || w > kMaxImageWidthPx || h > kMaxImageHeightPx) {
    *why = "image size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1x1.." +
           std::to_string(kMaxImageWidthPx) + "x" + std::to_string(kMaxImageHeightPx);
    return false;
  }
  const size_t expected = static_cast<size_t>(w) * static_cast<size_t>(h) * 3;
  if (cam.yuv().size() != expected) {
    *why = "image of " + std::to_string(w) + "x" + std::to_string(h) + " needs " + std::to_string(expected) +
           " YUV bytes, the frame has " + std::to_string(cam.yuv().size());
    return false;
  }
  out->width_px = w;
  out->height_px = h;
  out->yuv.assign(cam.yuv().begin(), cam.yuv().end());
  return true;
}

}  // namespace

bool from_sensor_frame(const legged::msg::SensorFrame& f, RobotInputs* in, std::string* why) {
  const auto& cam = f.camera();
  in->tick = f.tick();
  in->blobs.clear();
  in->image = CameraImage{};
  if (cam.mode() == legged::msg::CAMERA_MODE_IMAGE) {
    if (!camera_image_from(cam, &in->image, why)) return false;
  } else if (cam.mode() != legged::msg::CAMERA_MODE_BLOBS) {
    *why = "camera mode " + std::to_string(static_cast<int>(cam.mode())) + " is not image or blobs";
    return false;
  }
  for (const auto& b : cam.blobs()) {
    const auto colour = colour_class_from_wire(b.colour());
    if (!colour) {
      *why = "blob colour " + std::to_string(b.colour()) + " is not a colour class";
      return false;
    }
    if (b.x_min_px() > b.x_max_px() || b.y_min_px() > b.y_max_px() || b.x_max_px() >= cam.width_px() ||
        b.y_max_px() >= cam.height_px() || !std::isfinite(b.centroid_x_px()) || !std::isfinite(b.centroid_y_px())) {
      *why = "blob bounds outside the " + std::to_string(cam.width_px()) + "x" + std::to_string(cam.height_px()) +
             " image";
      return false;
    }
    Blob out;
    out.colour = *colour;
    out.x_min_px = b.x_min_px();
    out.y_min_px = b.y_min_px();
    out.x_max_px = b.x_max_px();
    out.y_max_px = b.y_max_px();
    out.pixel_count = b.pixel_count();
    out.centroid_x_px = b.centroid_x_px();
    out.centroid_y_px = b.centroid_y_px();
    in->blobs.push_back(out);
  }
  const auto& j = f.joints();
  for (float v : {j.head_tilt_rad(), j.head_pan_rad(), j.head_roll_rad(), j.mouth_rad(), f.ir_range_m(),
                  f.mouth_load()}) {
    if (!std::isfinite(v)) {
      *why = "a joint or sensor reading is not a finite number";
      return false;
    }
  }
  in->joints.head_tilt_rad = j.head_tilt_rad();
  in->joints.head_pan_rad = j.head_pan_rad();
  in->joints.head_roll_rad = j.head_roll_rad();
  in->joints.mouth_rad = j.mouth_rad();
  for (int i = 0; i < 12; ++i) in->joints.leg_rad[i] = j.leg_rad()[i];
  in->ir_range_m = f.ir_range_m();
  in->chin_switch = f.chin_switch();
  in->mouth_load = f.mouth_load();
  return true;
}

void to_actuator_command(RobotId id, int64_t tick, const RobotOutputs& out, legged::msg::ActuatorCommand* cmd) {
  cmd->robot_id(id.wire());
  cmd->tick(static_cast<int32_t>(tick));
  for (int k = 0; k < 5; ++k) {
    const JointAngles& src = out.frames[k];
    auto& dst = cmd->frames()[k];
    for (int i = 0; i < 12; ++i) dst.leg_rad()[i] = static_cast<float>(src.leg_rad[i]);
    dst.head_tilt_rad(static_cast<float>(src.head_tilt_rad));
    dst.head_pan_rad(static_cast<float>(src.head_pan_rad));
    dst.head_roll_rad(static_cast<float>(src.head_roll_rad));
    dst.mouth_rad(static_cast<float>(src.mouth_rad));
  }
  auto& w = cmd->walk();
  w.walk_type(walk_type_octet(out.walk.walk_type));
  w.forward_m_per_step(static_cast<float>(out.walk.forward_m_per_step));
  w.left_m_per_step(static_cast<float>(out.walk.left_m_per_step));
  w.turn_ccw_rad_per_step(static_cast<float>(out.walk.turn_ccw_rad_per_step));
  w.step_period_s(static_cast<float>(out.walk.step_period_s));
  w.head_type(static_cast<uint8_t>(out.walk.head_type));
  w.head_tilt_rad(static_cast<float>(out.walk.head_tilt_rad));
  w.head_pan_rad(static_cast<float>(out.walk.head_pan_rad));
  w.mouth_rad(static_cast<float>(out.walk.mouth_rad));
  cmd->odometry().dx_m(static_cast<float>(out.odometry.dx_m));
  cmd->odometry().dy_m(static_cast<float>(out.odometry.dy_m));
  cmd->odometry().dheading_rad(static_cast<float>(out.odometry.dheading_rad));
}

void to_robot_status(RobotId id, int64_t tick, const RobotOutputs& out, uint32_t cycle_ns,
                     legged::msg::RobotStatus* s) {
  s->robot_id(id.wire());
  s->tick(static_cast<int32_t>(tick));
  s->belief_pose().x_m(out.belief.pose.x_m);
  s->belief_pose().y_m(out.belief.pose.y_m);
  s->belief_pose().heading_rad(out.belief.pose.heading_rad);
  s->pose_confidence(static_cast<float>(out.belief.pose_confidence));
  s->ball_known(out.belief.ball_known);
  s->ball_x_m(out.belief.ball_m.x);
  s->ball_y_m(out.belief.ball_m.y);
  s->ball_confidence(static_cast<float>(out.belief.ball_confidence));
  s->skill(out.skill.substr(0, 32));
  s->cycle_ns(cycle_ns);
}

}  // namespace legged::robot
