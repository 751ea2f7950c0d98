#include "launch/sim/brain_world_bridge.h"

#include <utility>

#include "worldsim/physics/walk_command.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::sim {

namespace {

// Everything but the camera.
robot::RobotInputs sensor_inputs(const worldsim::World& world, int wire_id, const GameState& game) {
  const worldsim::SensorReadings s = worldsim::read_sensors(world, wire_id);
  robot::RobotInputs in;
  in.tick = world.tick();
  in.game = game;
  in.joints.head_tilt_rad = s.head_tilt_rad;
  in.joints.head_pan_rad = s.head_pan_rad;
  in.joints.mouth_rad = s.mouth_rad;
  in.joints.leg_rad = s.leg_rad;
  in.ir_range_m = s.ir_range_m;
  in.chin_switch = s.chin_switch;
  in.mouth_load = s.mouth_load;
  return in;
}

worldsim::ImageCameraDef at_model_resolution(worldsim::ImageCameraDef def, const RobotModel& model) {
  def.width_px = model.camera.width_px;
  def.height_px = model.camera.height_px;
  return def;
}

}  // namespace

robot::RobotInputs robot_inputs(const worldsim::World& world, const worldsim::BlobCamera& camera,
                                const worldsim::Scene& scene, int wire_id, const GameState& game) {
  robot::RobotInputs in = sensor_inputs(world, wire_id, game);
  in.blobs = camera.render_blobs(scene, wire_id);
  return in;
}

SimCamera::SimCamera(const FieldModel& field, const RobotModel& model, worldsim::CameraMode mode,
                     const worldsim::ImageCameraDef& image_def)
    : mode_(mode), blobs_(field, model) {
  if (mode_ == worldsim::CameraMode::kImage) {
    image_ = std::make_unique<worldsim::ImageCamera>(field, model, at_model_resolution(image_def, model));
  }
}

void SimCamera::fill(const worldsim::World& world, const worldsim::Scene& scene, int wire_id,
                     robot::RobotInputs* in) const {
  in->blobs.clear();
  in->image = robot::CameraImage{};
  if (mode_ == worldsim::CameraMode::kBlobs) {
    in->blobs = blobs_.render_blobs(scene, wire_id);
    return;
  }
  worldsim::YuvFrame frame =
      image_->render(scene, wire_id, world.def().seed, world.tick(), world.robot(wire_id).omega_radps);
  in->image.width_px = frame.width;
  in->image.height_px = frame.height;
  in->image.yuv = std::move(frame.yuv);
}

robot::RobotInputs robot_inputs(const worldsim::World& world, const SimCamera& camera, const worldsim::Scene& scene,
                                int wire_id, const GameState& game) {
  robot::RobotInputs in = sensor_inputs(world, wire_id, game);
  camera.fill(world, scene, wire_id, &in);
  return in;
}

worldsim::RobotCommand body_command(const robot::WalkCommand& walk, const robot::JointAngles& last_frame) {
  worldsim::RobotCommand c;
  c.present = true;
  worldsim::set_walk_velocity(walk.walk_type, walk.forward_m_per_step, walk.left_m_per_step,
                              walk.turn_ccw_rad_per_step, walk.step_period_s, &c);
  c.head_tilt_rad = last_frame.head_tilt_rad;
  c.head_pan_rad = last_frame.head_pan_rad;
  c.mouth_rad = last_frame.mouth_rad;
  return c;
}

worldsim::RobotCommand body_command(const robot::RobotOutputs& out) {
  worldsim::RobotCommand c = body_command(out.walk, out.frames.back());
  for (int k = 0; k < kSubstepsPerTick; ++k) c.leg_frames[k] = out.frames[k].leg_rad;
  c.has_leg_frames = true;
  return c;
}

}  // namespace legged::sim
