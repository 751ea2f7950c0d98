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
// At start it announces itself as "legged robot <team>-<player> #<k>" (k its
// incarnation) and refuses to run (exit 2) when a robot with the same team,
// player and incarnation, or a later incarnation, is already on the domain;
// a restarted robot (k >= 1) is not refused for its dead predecessor, which
// discovery may still list for a few seconds. A restarted robot starts
// unplaced (a rebooted robot has lost its belief) and sends its hello
// every 100 ms until its first frame, so the world can send it the frame
// of the tick in progress.
//
// A SensorFrame for the tick the robot answered last (a restarted world
// asking again) is answered with the same ActuatorCommand, unchanged: the
// brain never runs a tick twice. It ends when the game is FINISHED, on
// SIGINT/SIGTERM, or when the world has been silent for peer_timeout_s.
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
  std::string timing_out;             // write {"cycles","brain_us_per_cycle","teamcomm"} here at the end
  bool teamcomm = true;               // publish and read the team's TeamMessage topic (docs/teamcomm.md)
  int teamcomm_wait_ms = 1000;        // longest wait for a teammate's due report before it counts as silent
  std::string colour_table;           // image mode's colour table; empty: the default (default_colour_table.h)
  std::string dump_dir;               // --dump: write every dump_every-th frame as a PNG here
  int dump_every = 25;                // frames (25 = once per simulated second)
};

int run_robot_node(const RobotNodeOptions& options);

}  // namespace legged::robot
