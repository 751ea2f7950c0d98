#include "engine/robot_cycle.h"

#include <string>
#include <utility>

#include "actuator.h"
#include "worldsim/app/msg_convert.h"

namespace legged::engine {

Status cycle_robot(RobotId id, robot::RobotBrain& brain, const legged::msg::SensorFrame& frame, const GameState& game,
                   std::vector<teamcomm::TeamReport> teammates, robot::RobotTickResult* cycle,
                   std::optional<worldsim::WireCommand>* command) {
  legged::msg::ActuatorCommand sample;
  std::string frame_fault;
  *cycle = robot::run_robot_tick(id, brain, frame, game, std::move(teammates), &sample, &frame_fault);
  if (!frame_fault.empty()) return Status::Error("SensorFrame of " + id.name() + " refused: " + frame_fault);
  *command = worldsim::wire_command_of(sample);
  return Status::Ok();
}

}  // namespace legged::engine
