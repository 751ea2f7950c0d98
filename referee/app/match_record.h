// What the referee records of a match: the truth hash over every tick's
// exact world state, the optional match log, and the result JSON at the end.
//
// The log (common/matchlog/: JSON lines or MCAP, by the file's extension)
// holds, in tick order: the match's meta record first, then per tick its
// WorldTruth, the GameState when it changed, the tick's events, and every
// kRobotStatusEveryTicks-th tick each robot's newest RobotStatus that is
// newer than the one logged before (given with on_robot_status()). Nothing
// logged enters a decision or the truth hash: a match is the same with and
// without a log.
//
// Result JSON (the launcher adds "processes" and its own "wall_s"):
//   {"home","away","score":[h,a],"status":"finished"|"stopped","seed",
//    "half_s","ticks","playing_ticks","sim_s","wall_s","camera",
//    "missed_answers":[per robot wire id],"events":[{"tick","type","detail",
//    "robots","team"}],"commands":[{"tick","command_id","verb","type"
//    (applied|rejected),"detail","robots"}],"truth_hash"}
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/hash.h"
#include "common/core/status.h"
#include "common/matchlog/log_writer.h"
#include "referee/rules/referee_core.h"
#include "status.h"
#include "world.h"

namespace legged::referee {

// What the record states of the match, and where it writes.
struct MatchRecordDef {
  std::string home = "unsw";
  std::string away = "cmu";
  uint64_t seed = 1;
  std::string camera_mode = "blobs";
  std::string result_path;  // empty: no result file
  std::string log_path;     // empty: no log; .jsonl or .mcap (matchlog::log_format_of)
};

// Robot beliefs go into the log every this many ticks (12.5 Hz).
inline constexpr int64_t kRobotStatusEveryTicks = 2;

class MatchRecord {
 public:
  MatchRecord(MatchRecordDef def, const RulesDef& rules);
  ~MatchRecord();
  MatchRecord(const MatchRecord&) = delete;
  MatchRecord& operator=(const MatchRecord&) = delete;

  // Creates the log (truncating it) and writes its meta record; an error
  // for an unknown format or an unwritable file. Nothing to do without a
  // log path.
  Status open_log();
  // Called once per tick with the truth and the referee's answer to it.
  void on_tick(const legged::msg::WorldTruth& truth, const RefereeStep& step);
  // A robot's status, whenever one arrives (any order, any thread that
  // owns this record: the caller serialises calls); only the newest per
  // robot is kept until the next status tick logs it. Ignored without a log.
  void on_robot_status(const legged::msg::RobotStatus& status);
  // Finishes the log (an MCAP file's summary and footer); the first write
  // error of the match, if any. The destructor closes an unclosed log.
  Status close_log();
  Status write_result(const RefereeCore& core, bool finished) const;

  uint64_t truth_hash() const { return hash_.value(); }

 private:
  MatchRecordDef o_;
  RulesDef rules_;
  void log(matchlog::RecordKind kind, int64_t tick, nlohmann::json body);
  void log_robot_statuses(int64_t tick);

  Fnv1a64 hash_;
  std::unique_ptr<matchlog::LogWriter> log_;
  Status log_status_;  // the first write error
  nlohmann::json last_logged_game_;
  std::array<std::optional<legged::msg::RobotStatus>, kMaxRobots> newest_status_;
  std::array<int64_t, kMaxRobots> logged_status_tick_{{-1, -1, -1, -1, -1, -1}};
  int64_t ticks_ = 0;
  std::array<int64_t, kMaxRobots> missed_answers_{};  // ticks a robot's command was late or missing
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace legged::referee
