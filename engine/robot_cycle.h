// One robot's part of a tick as the engine runs it, in a match and in a set
// piece alike: run_robot_tick() on its SensorFrame, and the ActuatorCommand
// it answers as the world takes it off the wire (wire_command_of()).
//
// An error when the robot's part refuses the frame: the engine rendered it,
// so the parts disagree and the tick is not what it claims.
#pragma once

#include <optional>
#include <vector>

#include "common/core/game_state.h"
#include "common/core/robot_id.h"
#include "common/core/status.h"
#include "robot/app/robot_tick.h"
#include "robot/core/robot_brain.h"
#include "sensor.h"
#include "worldsim/journal/tick_inputs.h"

namespace legged::engine {

Status cycle_robot(RobotId id, robot::RobotBrain& brain, const legged::msg::SensorFrame& frame, const GameState& game,
                   std::vector<teamcomm::TeamReport> teammates, robot::RobotTickResult* cycle,
                   std::optional<worldsim::WireCommand>* command);

}  // namespace legged::engine
