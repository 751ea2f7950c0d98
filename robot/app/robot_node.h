// The robot process: one DDS participant running one robot's whole onboard
// stack (robot/core/RobotBrain) at the camera's 25 Hz, in lockstep with the
// world: for each SensorFrame(t) it waits (bounded) until it holds the
// GameState revision the frame names, runs
// the brain, and answers with ActuatorCommand(t) and RobotStatus(t). It
// never reads WorldTruth.
//
// With teamcomm on it also publishes its team report at its send ticks
// (before the ActuatorCommand of the tick) and runs tick t only once it holds
// each active teammate's report due before t, waiting at most
// teamcomm_wait_ms (teamcomm/dds/team_channel.h, docs/teamcomm.md).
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
  std::string timing_out;             // write {"cycles","brain_us_per_cycle","teamcomm"} here at the end
  bool teamcomm = true;               // publish and read the team's TeamMessage topic (docs/teamcomm.md)
  int teamcomm_wait_ms = 1000;        // longest wait for a teammate's due report before it counts as silent
  std::string colour_table;           // image mode's colour table; empty: the default (default_colour_table.h)
  std::string dump_dir;               // --dump: write every dump_every-th frame as a PNG here
  int dump_every = 25;                // frames (25 = once per simulated second)
};

int run_robot_node(const RobotNodeOptions& options);

}  // namespace legged::robot
