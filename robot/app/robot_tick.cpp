#include "robot/app/robot_tick.h"

#include <utility>

#include "robot/app/robot_msg.h"

namespace legged::robot {

RobotTickResult run_robot_tick(RobotId id, RobotBrain& brain, const legged::msg::SensorFrame& frame, const GameState& game,
                            std::vector<teamcomm::TeamReport> teammates, legged::msg::ActuatorCommand* command,
                            std::string* frame_fault) {
  const int64_t t = frame.tick();
  RobotTickResult r;
  RobotInputs& in = r.inputs;
  frame_fault->clear();
  if (!from_sensor_frame(frame, &in, frame_fault)) {
    in = RobotInputs{};
    in.tick = t;
  }
  in.game = game;
  in.teammates = std::move(teammates);
  r.outputs = brain.step(in);
  to_actuator_command(id, t, r.outputs, command);
  return r;
}

}  // namespace legged::robot
