// The referee process: reads WorldTruth(t), runs the rules core, publishes
// the WorldControls it decides and GameState(t) (the world waits for it:
// the referee is part of the lockstep), publishes every decision as a
// RefereeEvent, and at the end writes the match result JSON.
// --log FILE.mcap or FILE.jsonl writes the match log (match_record.h:
// WorldTruth every tick, GameState changes, events, and the robots'
// beliefs, read from RobotStatus only while it logs: robot_status_feed.h).
// RefereeCommands are read between ticks and passed to the next tick's
// step; every one is answered with a RefereeEvent carrying its command_id
// (type "applied" or "rejected").
//
// Durability (docs/reliability.md): with --journal FILE every decided tick
// (its WorldTruth and the orders applied) is appended and flushed before
// anything of that tick is published. With --resume the referee first
// rebuilds its whole state (core, control seq numbers, GameState
// revisions, truth hash, log) by replaying FILE through the same code, then
// re-sends its last GameStates and the last tick's controls and goes on.
// A WorldTruth for the tick it decided last (a restarted world asking
// again) is answered by re-sending that tick's controls. Mid-match it
// waits at most --peer-timeout-s for the next WorldTruth.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "common/core/game_state.h"
#include "common/dds/process_options.h"

namespace legged::referee {

struct RefereeNodeOptions : dds::ProcessOptions {
  std::string home = "unsw";
  std::string away = "cmu";
  double half_s = -1.0;          // > 0 overrides the rules file
  std::string rules_path;        // default <config_dir>/rules/robocup2000.yaml
  std::string result_path;       // empty: no result file
  std::string log_path;          // empty: no log; FILE.mcap or FILE.jsonl
  std::string camera_mode = "blobs";  // recorded in the result
  std::string journal_path;      // empty: no journal
  bool resume = false;           // rebuild from journal_path first
  int start_timeout_s = 60;
  bool manual = false;           // stay in INITIAL until a command moves on (rules auto_start false)
  bool gated = false;            // decide a tick only once granted (tick_gate.h)
  // Called in the referee's own thread after every tick it decided and
  // published (never while it replays a journal), with the state after
  // it and the tick decided. An observer: it must not block. Empty:
  // nothing is called.
  std::function<void(int64_t tick, const GameState& after)> on_decided;
};

// Referees one match on options.domain_id until its final whistle, a
// failure or dds::shutdown_requested(); returns the exit code. Several may
// run at once in one process, each in its own thread on its own domain
// (the tournament referee does): each has its own participant and state.
int run_referee_node(const RefereeNodeOptions& options);

}  // namespace legged::referee
