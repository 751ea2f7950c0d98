// A match log indexed by tick for the replay: the frame of any tick
// (frame_shape.h) in O(log n), and the timeline the page scrubs along.
//
// REQUIRES: the log's records in the order written (common/matchlog:
//           read_log()); truth every tick, game states on change, events,
//           robot statuses.
// PROVIDES: first_tick()/last_tick() of the truth records; frame_at(N) for
//           N clamped into that range: the truth of the newest truth tick
//           <= N, the game state in force at N, the newest status of each
//           robot whose belief tick is <= N, the last kFrameEvents events
//           <= N; timeline(): {"first_tick","last_tick","meta",
//           "events":[{"tick","type","detail"}...] (every event, in order)}.
//           Bodies are kept as compact JSON text (a 2 x 10 min log is a
//           few tens of MB in memory).
// Errors: a log without a single truth record is an error value.
// Thread-safe after construction (read only).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/status.h"
#include "common/matchlog/log_record.h"
#include "launch/view/frame_shape.h"

namespace legged::launch::view {

class ReplayIndex {
 public:
  static Expected<ReplayIndex> build(const std::vector<matchlog::LogRecord>& records);

  int64_t first_tick() const { return truths_.front().first; }
  int64_t last_tick() const { return truths_.back().first; }
  std::string frame_at(int64_t tick) const;
  const nlohmann::json& timeline() const { return timeline_; }

 private:
  using TickText = std::pair<int64_t, std::string>;
  // The newest entry with tick <= `tick` (null when none).
  static const TickText* at_or_before(const std::vector<TickText>& v, int64_t tick);

  std::vector<TickText> truths_;
  std::vector<TickText> games_;  // the "game" object's text
  std::vector<TickText> events_;
  std::vector<int64_t> goal_ticks_;
  std::vector<int64_t> not_playing_ticks_;
  std::vector<std::vector<TickText>> statuses_{kRobots};
  std::vector<nlohmann::json> game_objects_;  // parallel to games_, for the clock
  nlohmann::json timeline_;
};

}  // namespace legged::launch::view
