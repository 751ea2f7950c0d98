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
// ids are wire robot ids (common/core/robot_id.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/core/timing.h"

namespace legged::matchlog {

enum class RecordKind { kMeta, kTruth, kGameState, kEvent, kRobotStatus };

// The name of a kind as it appears in a file ("meta", "truth", "game_state",
// "event", "robot_status"): the JSON-lines "kind" field and the MCAP
// channel's topic.
const char* record_kind_name(RecordKind kind);
std::optional<RecordKind> record_kind_from_name(const std::string& name);

struct LogRecord {
  RecordKind kind = RecordKind::kTruth;
  int64_t tick = 0;       // the simulated tick the record belongs to (0 for kMeta)
  nlohmann::json body = nlohmann::json::object();
};

// Simulated time of a tick in nanoseconds: the MCAP log_time of its records.
inline constexpr uint64_t tick_log_time_ns(int64_t tick) {
  return tick <= 0 ? 0 : static_cast<uint64_t>(tick) * static_cast<uint64_t>(kTickS * 1e9 + 0.5);
}

}  // namespace legged::matchlog
