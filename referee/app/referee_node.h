// The referee process: reads WorldTruth(t), runs the rules core, publishes
// the WorldControls it decides and GameState(t) (the world waits for it:
// the referee is part of the lockstep), publishes every decision as a
// RefereeEvent, and at the end writes the match result JSON.
// --log writes WorldTruth every tick and every GameState change as JSON
// lines, for later replay.
// RefereeCommands are read between ticks and passed to the next tick's
// step; every one is answered with a RefereeEvent carrying its command_id
// (type "applied" or "rejected").
#pragma once

#include <cstdint>
#include <string>

#include "common/dds/process_options.h"

namespace legged::referee {

struct RefereeNodeOptions : dds::ProcessOptions {
  std::string home = "unsw";
  std::string away = "cmu";
  double half_s = -1.0;          // > 0 overrides the rules file
  std::string rules_path;        // default <config_dir>/rules/robocup2000.yaml
  std::string result_path;       // empty: no result file
  std::string log_path;          // empty: no log
  std::string camera_mode = "blobs";  // recorded in the result
  int truth_timeout_ms = 15000;
  int start_timeout_s = 60;
  bool manual = false;           // stay in INITIAL until a command moves on (rules auto_start false)
};

int run_referee_node(const RefereeNodeOptions& options);

}  // namespace legged::referee
