// The robot's part of the lockstep tick (docs/architecture.md), the same in
// the robot process and in the in-process match (engine/):
//
//   REQUIRES: the robot's SensorFrame(t), the GameState of the revision the
//             frame names, and the teammates' reports delivered for t;
//   PROVIDES: the brain's inputs and outputs of the tick, and the
//             ActuatorCommand(t) that carries the outputs.
//
// A malformed frame is refused with a reason in *frame_fault (the caller
// reports it) and the brain runs tick t on empty sensor inputs: the robot
// keeps its cycle and its command goes out.
//
// Thread-safety: the brain is used by one thread at a time.
#pragma once

#include <string>
#include <vector>

#include "actuator.h"
#include "common/core/game_state.h"
#include "robot/core/robot_brain.h"
#include "sensor.h"

namespace legged::robot {

struct RobotTickResult {
  RobotInputs inputs;  // as the brain got them (the camera image, for --dump)
  RobotOutputs outputs;
};

RobotTickResult run_robot_tick(RobotId id, RobotBrain& brain, const legged::msg::SensorFrame& frame, const GameState& game,
                            std::vector<teamcomm::TeamReport> teammates, legged::msg::ActuatorCommand* command,
                            std::string* frame_fault);

}  // namespace legged::robot
