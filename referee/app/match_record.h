// What the referee records of a match: the truth hash over every tick's
// exact world state, the optional JSON-lines log (WorldTruth every tick,
// GameState on every change), and the result JSON at the end.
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
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/hash.h"
#include "common/core/status.h"
#include "referee/rules/referee_core.h"
#include "world.h"

namespace legged::referee {

// What the record states of the match, and where it writes.
struct MatchRecordDef {
  std::string home = "unsw";
  std::string away = "cmu";
  uint64_t seed = 1;
  std::string camera_mode = "blobs";
  std::string result_path;  // empty: no result file
  std::string log_path;     // empty: no log
};

class MatchRecord {
 public:
  MatchRecord(MatchRecordDef def, const RulesDef& rules);

  Status open_log();
  // Called once per tick with the truth and the referee's answer to it.
  void on_tick(const legged::msg::WorldTruth& truth, const RefereeStep& step);
  Status write_result(const RefereeCore& core, bool finished) const;

  uint64_t truth_hash() const { return hash_.value(); }

 private:
  MatchRecordDef o_;
  RulesDef rules_;
  Fnv1a64 hash_;
  std::ofstream log_;
  nlohmann::json last_logged_game_;
  int64_t ticks_ = 0;
  std::array<int64_t, kMaxRobots> missed_answers_{};  // ticks a robot's command was late or missing
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace legged::referee
