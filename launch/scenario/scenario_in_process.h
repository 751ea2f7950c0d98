// Runs one scenario's timeline against an in-process match (`match:
// in_process: true`; engine/in_process_match.h), as ScenarioDriver does
// against a gated DDS match: the snapshot of tick T is the match as the
// referee left it after T (its published GameState, every event and
// answer of ticks <= T) with WorldTruth(T + 1) and the robots' beliefs of
// T + 1; the actions the timeline returns are the referee's orders at
// T + 1, the tick a gated referee applies them at. When the timeline ends
// the match is ended (`state finished`, or to its whistle with end:
// whistle). Kill, restart and stop need processes: the parser refuses them
// in an in-process scenario.
//
// Not thread-safe: the match's thread calls orders().
#pragma once

#include <cstdint>
#include <vector>

#include "engine/in_process_match.h"
#include "launch/match_result.h"
#include "launch/scenario/scenario_timeline.h"

namespace legged::launch::scenario {

class InProcessScenario {
 public:
  explicit InProcessScenario(const Scenario& scenario);

  // The OrderSource of the match.
  std::vector<referee::RefereeOrder> orders(const engine::OrderView& view);

  const Timeline& timeline() const { return timeline_; }
  // The newest tick whose snapshot the timeline has seen (-1: none).
  int64_t last_tick() const { return last_tick_; }

 private:
  void take_events(const referee::RefereeCore& core);
  static std::vector<referee::RefereeOrder> to_orders(const std::vector<Action>& actions);

  const Scenario& scenario_;
  Timeline timeline_;
  bool started_ = false;
  bool ended_ = false;
  int64_t hold_ = 0;
  int64_t last_tick_ = -1;
  std::vector<SeenEvent> events_;
  size_t events_taken_ = 0;
  size_t answers_taken_ = 0;
};

}  // namespace legged::launch::scenario
