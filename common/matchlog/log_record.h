// The match log's records: what a match log holds, independent of its file
// format (JSON lines or MCAP, see log_writer.h / log_reader.h).
//
// A log is a sequence of records in the order they were written. Every
// record's body is one JSON object whose shape depends on its kind
// (docs/viewer.md lists every field with its unit):
//   kMeta         once, first: {"home","away","seed","half_s","camera"}
//   kTruth        every tick: {"tick","sim_time_s","ball":[x_m,y_m],
//                 "ball_velocity":[vx_mps,vy_mps],"robots":[{"id","x_m","y_m",
//                 "heading_rad","active","answered"}],"paused","state_hash"}
//   kGameState    on every change (the clock counting down is not a change):
//                 {"game":{"tick","revision","state","half","half_remaining_s",
//                 "kickoff_team","paused","teams":[{"name","score",
//                 "attacks_yellow","penalized","active"}]}}
//   kEvent        each referee event: {"tick","type","detail","robots"}
//   kRobotStatus  each robot's belief, at least 5 times a simulated second:
//                 {"tick","id","belief":{"x_m","y_m","heading_rad",
//                 "confidence"},"ball_known","ball":[x_m,y_m],
//                 "ball_confidence","skill"}
// Positions are in the field frame (metres, radians; DESIGN section 5);
// ids are wire robot ids (common/core/robot_id.h). docs/logs.md describes
// the formats, and record_schemas.h gives each body's JSON Schema.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/timing.h"

namespace legged::matchlog {

enum class RecordKind { kMeta, kTruth, kGameState, kEvent, kRobotStatus };
inline constexpr int kRecordKindCount = 5;
inline constexpr RecordKind kAllRecordKinds[kRecordKindCount] = {
    RecordKind::kMeta, RecordKind::kTruth, RecordKind::kGameState, RecordKind::kEvent, RecordKind::kRobotStatus};

// The name of a kind as it appears in a file ("meta", "truth", "game_state",
// "event", "robot_status"): the JSON-lines "kind" field and the MCAP
// channel's topic.
const char* record_kind_name(RecordKind kind);
std::optional<RecordKind> record_kind_from_name(const std::string& name);

struct LogRecord {
  RecordKind kind = RecordKind::kTruth;
  // The simulated tick at which the record was logged (0 for kMeta): the
  // MCAP log time. Ticks never decrease along a log. A kRobotStatus may be
  // logged after the tick of its belief (its body's "tick") when the status
  // came late; a JSON-lines file keeps only the body, so reading one back
  // gives every record its body's tick (game.tick for kGameState).
  int64_t tick = 0;
  nlohmann::json body = nlohmann::json::object();
};

// One tick of simulated time in nanoseconds.
inline constexpr uint64_t kTickNs = static_cast<uint64_t>(kTickS * 1e9 + 0.5);

// Simulated time of a tick in nanoseconds: the MCAP log_time of its records.
inline constexpr uint64_t tick_log_time_ns(int64_t tick) {
  return tick <= 0 ? 0 : static_cast<uint64_t>(tick) * kTickNs;
}
// The tick a log time belongs to (the inverse of tick_log_time_ns).
inline constexpr int64_t tick_of_log_time_ns(uint64_t log_time_ns) {
  return static_cast<int64_t>(log_time_ns / kTickNs);
}

}  // namespace legged::matchlog
