#include "launch/sim/brain_world_bridge.h"

#include "worldsim/physics/walk_command.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::sim {

robot::RobotInputs robot_inputs(const worldsim::World& world, const worldsim::BlobCamera& camera,
                                const worldsim::Scene& scene, int wire_id, const GameState& game) {
  const worldsim::SensorReadings s = worldsim::read_sensors(world, wire_id);
  robot::RobotInputs in;
  in.tick = world.tick();
  in.game = game;
  in.blobs = camera.render_blobs(scene, wire_id);
  in.joints.head_tilt_rad = s.head_tilt_rad;
  in.joints.head_pan_rad = s.head_pan_rad;
  in.joints.mouth_rad = s.mouth_rad;
  in.ir_range_m = s.ir_range_m;
  in.chin_switch = s.chin_switch;
  in.mouth_load = s.mouth_load;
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
  for (int k = 0; k < worldsim::kSubstepsPerTick; ++k) c.leg_frames[k] = out.frames[k].leg_rad;
  c.has_leg_frames = true;
  return c;
}

}  // namespace legged::sim
