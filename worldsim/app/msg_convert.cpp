#include "worldsim/app/msg_convert.h"

#include "worldsim/physics/walk_command.h"

#include <cmath>

namespace legged::worldsim {

namespace {

bool finite_all(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

std::optional<RobotCommand> to_robot_command(const legged::msg::ActuatorCommand& cmd, std::string* why) {
  const auto& w = cmd.walk();
  const auto& last = cmd.frames()[4];
  if (!finite_all({w.forward_m_per_step(), w.left_m_per_step(), w.turn_ccw_rad_per_step(), w.step_period_s(),
                   last.head_tilt_rad(), last.head_pan_rad(), last.mouth_rad()})) {
    *why = "walk request or head target is not a finite number";
    return std::nullopt;
  }
  if (w.step_period_s() < 0.0 || w.step_period_s() > 10.0) {
    *why = "step_period_s " + std::to_string(w.step_period_s()) + " is outside 0..10";
    return std::nullopt;
  }
  RobotCommand c;
  for (int k = 0; k < kSubstepsPerTick; ++k) {
    for (int j = 0; j < 12; ++j) {
      const double v = cmd.frames()[k].leg_rad()[j];
      if (!std::isfinite(v)) {
        *why = "frame " + std::to_string(k) + " leg joint " + std::to_string(j) + " is not a finite number";
        return std::nullopt;
      }
      c.leg_frames[k][j] = v;
    }
  }
  c.has_leg_frames = true;
  c.present = true;
  set_walk_velocity(w.walk_type(), w.forward_m_per_step(), w.left_m_per_step(), w.turn_ccw_rad_per_step(),
                    w.step_period_s(), &c);
  c.head_tilt_rad = last.head_tilt_rad();
  c.head_pan_rad = last.head_pan_rad();
  c.mouth_rad = last.mouth_rad();
  return c;
}

void fill_sensor_frame(const World& world, int wire_id, uint32_t game_revision, const BlobList& blobs, const SensorReadings& s,
                       legged::msg::SensorFrame* out) {
  const RobotModel& model = world.def().robot;
  out->robot_id(static_cast<uint16_t>(wire_id));
  out->tick(static_cast<int32_t>(world.tick()));
  out->game_revision(game_revision);
  auto& cam = out->camera();
  cam.mode(legged::msg::CAMERA_MODE_BLOBS);
  cam.width_px(static_cast<uint16_t>(model.camera.width_px));
  cam.height_px(static_cast<uint16_t>(model.camera.height_px));
  cam.yuv().clear();
  auto& out_blobs = cam.blobs();
  out_blobs.clear();
  for (const Blob& b : blobs) {
    if (out_blobs.size() >= 256) break;
    legged::msg::Blob m;
    m.colour(static_cast<uint8_t>(b.colour));
    m.x_min_px(static_cast<uint16_t>(b.x_min_px));
    m.y_min_px(static_cast<uint16_t>(b.y_min_px));
    m.x_max_px(static_cast<uint16_t>(b.x_max_px));
    m.y_max_px(static_cast<uint16_t>(b.y_max_px));
    m.pixel_count(b.pixel_count);
    m.centroid_x_px(static_cast<float>(b.centroid_x_px));
    m.centroid_y_px(static_cast<float>(b.centroid_y_px));
    out_blobs.push_back(m);
  }
  auto& j = out->joints();
  j.head_tilt_rad(static_cast<float>(s.head_tilt_rad));
  j.head_pan_rad(static_cast<float>(s.head_pan_rad));
  j.head_roll_rad(0.0f);
  j.mouth_rad(static_cast<float>(s.mouth_rad));
  for (int k = 0; k < 12; ++k) j.leg_rad()[k] = static_cast<float>(s.leg_rad[k]);
  out->ir_range_m(static_cast<float>(s.ir_range_m));
  out->chin_switch(s.chin_switch);
  out->back_switch(false);
  out->mouth_load(static_cast<float>(s.mouth_load));
}

void set_camera_image(int width_px, int height_px, const std::vector<uint8_t>& yuv, legged::msg::SensorFrame* out) {
  auto& cam = out->camera();
  cam.mode(legged::msg::CAMERA_MODE_IMAGE);
  cam.width_px(static_cast<uint16_t>(width_px));
  cam.height_px(static_cast<uint16_t>(height_px));
  cam.blobs().clear();
  cam.yuv().assign(yuv.begin(), yuv.end());
}

void fill_world_truth(const World& world, const std::array<bool, kMaxRobots>& answered, uint32_t controls_applied,
                      legged::msg::WorldTruth* out) {
  out->tick(static_cast<int32_t>(world.tick()));
  out->sim_time_s(world.sim_time_s());
  const BallState& ball = world.ball();
  out->ball_x_m(ball.position_m.x);
  out->ball_y_m(ball.position_m.y);
  out->ball_vx_mps(ball.velocity_mps.x);
  out->ball_vy_mps(ball.velocity_mps.y);
  auto& robots = out->robots();
  robots.clear();
  for (int id = 0; id < kMaxRobots; ++id) {
    const RobotState& r = world.robot(id);
    legged::msg::RobotTruth t;
    t.robot_id(static_cast<uint16_t>(id));
    t.pose().x_m(r.pose.x_m);
    t.pose().y_m(r.pose.y_m);
    t.pose().heading_rad(r.pose.heading_rad);
    t.vx_mps(r.velocity_mps.x);
    t.vy_mps(r.velocity_mps.y);
    t.omega_radps(r.omega_radps);
    t.active(r.active);
    t.answered(answered[id]);
    robots.push_back(t);
  }
  const auto goal = world.ball_in_goal();
  out->ball_in_goal(!goal ? legged::msg::GOAL_NONE
                          : (*goal == GoalColour::kYellow ? legged::msg::GOAL_YELLOW : legged::msg::GOAL_BLUE));
  out->paused(world.paused());
  out->controls_applied(controls_applied);
  out->state_hash(world.state_hash());
}

}  // namespace legged::worldsim
