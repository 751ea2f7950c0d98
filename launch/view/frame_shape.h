// The one frame the page draws, live and in replay, made of the match
// log's record bodies (common/matchlog/log_record.h):
//   {"kind":"frame","mode":"live"|"replay","tick":N,
//    "truth":  the kTruth body of tick N (null before the first),
//    "game":   the kGameState body's "game" in force at N (null before the first),
//    "clock_s": the half's remaining time at N (clock_at()),
//    "statuses":[six kRobotStatus bodies, by wire id, each the newest at or
//               before N, null for a robot not heard yet],
//    "events": [the last kFrameEvents kEvent bodies at or before N, oldest first]}
// and the hello message with the field the page draws (hello_message()).
// Pure functions; thread-safe.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/field/field_model.h"

namespace legged::launch::view {

enum class FrameMode { kLive, kReplay };
inline constexpr size_t kFrameEvents = 12;
inline constexpr int kRobots = 6;

// The parts of a frame as JSON text (empty string: null).
struct FrameParts {
  int64_t tick = -1;
  std::string truth;
  std::string game;
  double clock_s = 0.0;
  std::array<std::string, kRobots> statuses;
  std::vector<std::string> events;  // oldest first, at most kFrameEvents
};

std::string frame_text(FrameMode mode, const FrameParts& parts);

// What the clock needs besides the GameState in force: the newest "goal"
// event's tick and the newest tick at which a GameState said a state other
// than "playing" (-1: none). The clock stands from a goal until the next
// kick-off: the referee shows PLAYING while it celebrates.
struct ClockContext {
  int64_t last_goal_tick = -1;
  int64_t last_not_playing_tick = -1;
};

// The half's remaining time at `tick` (s): the GameState's, counted down by
// kTickS per tick since the GameState's tick while the clock runs (playing,
// not paused, not celebrating a goal), never below 0. 0 for a null game.
double clock_at(const nlohmann::json& game, int64_t tick, const ClockContext& context);

// {"length_m","width_m","goal_width_m","goal_depth_m","penalty_depth_m",
//  "penalty_width_m","ball_diameter_m","beacon_diameter_m",
//  "border":[[x_m,y_m]...],"beacons":[{"name","x_m","y_m","top","bottom"}],
//  "view_margin_m"}: the page draws the field plus view_margin_m on each side.
nlohmann::json field_json(const FieldModel& field);

// The first message a client gets: {"kind":"hello","mode":"live"|"replay",
// "field":field_json(),"timeline":`timeline` (replay) or null}.
std::string hello_message(FrameMode mode, const FieldModel& field, const nlohmann::json& timeline);
inline constexpr double kViewMarginM = 0.3;

}  // namespace legged::launch::view
