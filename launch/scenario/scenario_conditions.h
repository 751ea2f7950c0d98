// Evaluating a scenario Condition on one snapshot of a running match.
// Pure: the snapshot carries everything (GameState, ground truth, the
// events seen, the robots' beliefs); no DDS, no clock.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "launch/match_result.h"
#include "launch/scenario/scenario_def.h"

namespace legged::launch::scenario {

// The match as the referee left it after deciding `tick`: its GameState,
// every event of ticks <= tick, and the ground truth the next decision is
// made on (WorldTruth(tick + 1)).
struct Snapshot {
  int64_t tick = -1;
  GameState game;
  Vec2 ball_m;
  std::optional<GoalColour> ball_in_goal;
  std::array<Pose2D, kMaxRobots> robots{};
  const std::vector<SeenEvent>* events = nullptr;
  // A robot's own pose belief (RobotStatus) at the truth's tick, if known.
  std::function<std::optional<Pose2D>(RobotId)> belief;
};

struct Verdict {
  bool ok = false;
  std::string expected;  // the condition in words
  std::string seen;      // what the snapshot showed
};

bool event_matches(const EventMatcher& m, const SeenEvent& e);
std::string describe(const EventMatcher& m);

// Evaluates `c`; events count only when their tick is > after_tick (the
// step's start), unless c.since_start.
Verdict evaluate(const Condition& c, const Snapshot& s, int64_t after_tick);

}  // namespace legged::launch::scenario
