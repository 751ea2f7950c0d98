// The robot process: one DDS participant running one robot's whole onboard
// stack (robot/core/RobotBrain) at the camera's 25 Hz, in lockstep with the
// world: for each SensorFrame(t) it waits (bounded) until it holds the
// GameState revision the frame names, runs
// the brain, and answers with ActuatorCommand(t) and RobotStatus(t). It
// never reads WorldTruth.
//
// At start it announces itself as "legged robot <team>-<player>" and refuses
// to run (exit 2) when a robot with the same team and player is already on
// the domain. It ends when the game is FINISHED, on SIGINT/SIGTERM, or when
// the world has been silent for idle_timeout_s.
#pragma once

#include <cstdint>
#include <string>

#include "common/core/robot_id.h"
#include "common/dds/process_options.h"

namespace legged::robot {

struct RobotNodeOptions : dds::ProcessOptions {
  RobotId id;
  std::string team_config = "unsw";   // configs/teams/<name>.yaml
  int start_timeout_s = 60;
  int idle_timeout_s = 30;
  int game_timeout_ms = 5000;         // wait for GameState(t) after SensorFrame(t)
  std::string timing_out;             // write {"cycles","brain_us_per_cycle"} here at the end
};

int run_robot_node(const RobotNodeOptions& options);

}  // namespace legged::robot
