// The result file of `legged match`: assembled from the
// referee's own result when it wrote one, else from what the launcher's
// monitor saw over DDS, plus what the supervisor did; and written
// atomically, so a reader never sees half a file and no outcome leaves
// none.
//
// Fields added to the referee's result (referee/app/match_record.h):
//   "status"          "finished" (the referee's), or "aborted" when the match
//                     could not go on or was interrupted
//   "aborted_reason"  (aborted) e.g. "interrupted", "robot blue-2 killed by
//                     signal 9 (SIGKILL); restart limit 3 reached"
//   "failed_process"  (aborted) the process as "processes" names it
//                     ("worldsim", "referee", "robot red-1", ...) or null
//   "referee_status"  (aborted, from the referee's file) its own status,
//                     "stopped" when it was stopped by SIGTERM
//   "result_source"   "referee" (its file) or "monitor" (GameState and
//                     RefereeEvents seen over DDS: score, ticks, events,
//                     commands; no truth_hash)
//   "processes"       [{"name","pid","exit_code","restarts"}] one per process,
//                     its last incarnation ("signal" too when one killed it)
//   "restarts"        [RestartRecord] every loss, in the order noticed:
//                     {"process" (as "processes" names it), "tick", "exit_code"
//                     or "signal", "how", "wall_s", "restarted", then
//                     "incarnation", "backoff_ms", "restarted_wall_s" or
//                     "why_not"; robots also "lost_command_id",
//                     "lost_answered", "returned_tick", "returned_wall_s",
//                     "answered_after_s" (wall seconds from the death to the
//                     referee's robot_returned)}
//   "faults"          [FaultRecord] every fault asked for: {"kind" (kill|freeze),
//                     "process" (as --kill names it: "blue-2"), "tick", "origin"
//                     (--kill|--freeze|--chaos), "at_tick_seen" (null: it never
//                     fired), "wall_s", and for a freeze "freeze_ms",
//                     "continued_wall_s"}
//   "fresh_starts"    (only when there were any) [{"process", "how", "wall_s"}]:
//                     starts that failed before tick 0 (the world's or the
//                     referee's start handshake) after which every process
//                     was stopped and the match started again from nothing
//   "supervisor"      {"restart","max_restarts","restart_backoff_ms"}
//   "timing", "wall_s", "domain"
//   "secure"          whether the match ran with DDS-Security (docs/security.md)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/game_state.h"
#include "common/core/referee_event_type.h"
#include "common/core/status.h"
#include "launch/fault_schedule.h"
#include "launch/restart_policy.h"

namespace legged::launch {

// A RefereeEvent as the monitor saw it.
struct SeenEvent {
  int64_t tick = 0;
  std::string command_id;  // empty for the referee's own decisions
  RefereeEventType type = RefereeEventType::kKickoff;  // a decision, or kApplied/kRejected for a command
  bool accepted = false;
  std::string detail;
  std::vector<int> robots;

  bool operator==(const SeenEvent& o) const {
    return tick == o.tick && command_id == o.command_id && type == o.type && accepted == o.accepted &&
           detail == o.detail && robots == o.robots;
  }
};

// One death of a child before the final whistle.
struct RestartRecord {
  std::string process;       // as ProcessRecord names it, e.g. "robot blue-2"
  int64_t tick = -1;         // newest GameState tick the monitor had seen when the death was noticed
  int exit_code = 0;         // when term_signal == 0
  int term_signal = 0;       // the signal that killed it, 0 when it exited
  double wall_s = 0.0;       // noticed, wall seconds since the match started
  bool restarted = false;    // a new incarnation is started (after backoff_ms)
  int incarnation = 0;       // the new incarnation's number (1 for the first restart)
  int backoff_ms = 0;
  std::string why_not;       // when !restarted
  std::optional<double> restarted_wall_s;  // when the new incarnation was spawned
  // Robots: the referee told (robot_lost), and the referee's robot_returned.
  std::string lost_command_id;
  bool lost_answered = false;
  std::optional<int64_t> returned_tick;
  std::optional<double> returned_wall_s;
  std::optional<double> answered_after_s;  // returned_wall_s - wall_s
};

struct FaultRecord {
  Fault fault;
  std::optional<int64_t> at_tick_seen;  // the GameState tick seen when it fired
  std::optional<double> wall_s;         // when it fired
  std::optional<double> continued_wall_s;  // kFreeze: when SIGCONT was sent
};

struct ProcessRecord {
  std::string name;     // as the launcher names it: "worldsim", "referee", "robot red-1"
  int pid = -1;
  int exit_code = -1;   // its last incarnation's; 128+signal when killed
  int term_signal = 0;
  int restarts = 0;
};

// A start that failed before tick 0, and was done again from nothing.
struct FreshStartRecord {
  std::string process;  // the process whose failure ended the start, as ProcessRecord names it
  std::string how;      // describe_exit(): "exited with code 1", ...
  double wall_s = 0.0;  // noticed, wall seconds since the match started
};

struct MatchFacts {
  std::string home, away, camera;
  uint64_t seed = 0;
  double half_s = 0.0;
  int domain = 0;
  bool secure = false;  // the match ran with DDS-Security
  double wall_s = 0.0;
  bool finished = false;        // the referee ended the match with status "finished"
  std::string aborted_reason;   // when !finished
  std::string failed_process;   // when !finished, as ProcessRecord names it; empty: none (e.g. interrupted)
  std::optional<GameState> latest_game;  // the monitor's newest GameState
  std::vector<SeenEvent> events;         // the RefereeEvents the monitor saw, in order
  std::vector<ProcessRecord> processes;
  std::vector<RestartRecord> restarts;
  std::vector<FaultRecord> faults;
  std::vector<FreshStartRecord> fresh_starts;
  RestartPolicy policy;
  nlohmann::json timing = nlohmann::json::object();
};

// The result: `referee_result` (the referee's file, parsed; anything that
// is not an object with a "score" counts as none) with `facts` added as the
// header says; without it, the score, ticks, events and commands come from
// facts.latest_game and facts.events.
nlohmann::json assemble_result(const nlohmann::json& referee_result, const MatchFacts& facts);

nlohmann::json restart_json(const RestartRecord& r);
nlohmann::json fault_json(const FaultRecord& f);

// Writes `text` to a temporary file beside `path`, flushes it to disk and
// renames it over `path`: `path` holds the old content or the new, never
// part of either. Creates the directory when missing.
Status write_file_atomically(const std::string& path, const std::string& text);

}  // namespace legged::launch
