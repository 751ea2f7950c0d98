// Runs a scenario's steps against a sequence of snapshots. Pure and
// deterministic: the same snapshots give the same actions and verdict.
//
// The driver holds the match after every tick the timeline asks for
// (next_hold()), builds the Snapshot of that tick and calls at(). at()
// returns the actions to send now; the referee applies them at the next
// tick (a gated referee, referee/app/tick_gate.h). Step semantics:
//   - a step becomes current when the one before it is done, at tick S
//     (the first step: -1); its trigger fires at tick T >= S:
//       kNow        T = S, or S + 1 when the previous step sent actions (so
//                   its expectations see their effect on the GameState)
//       kAtTick     T = max(that, ticks)
//       kAfterTicks T = that + ticks
//       kWhen       the first T at which every condition holds; a step
//                   still waiting timeout_ticks after S fails there
//   - at T its `expect` conditions are checked (the first false one fails
//     the scenario: expected, seen, tick, line), then its actions are
//     returned;
//   - with `never`, the step then lasts span_ticks more; an event that
//     matches during (T, T + span] fails it.
// Events "since the step began" are those of ticks > S.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "launch/scenario/scenario_conditions.h"
#include "launch/scenario/scenario_def.h"

namespace legged::launch::scenario {

struct Failure {
  int line = 0;          // of the scenario file
  int64_t tick = 0;      // the tick it was seen at
  std::string step;      // the step's name, or "step N"
  std::string message;   // "expected ..., seen ..."
};

class Timeline {
 public:
  explicit Timeline(const Scenario& scenario);

  // The actions to apply at tick 0 (the initial placement).
  const std::vector<Action>& start() const { return scenario_.place; }
  // The earliest tick at which at() can make progress; only meaningful
  // while !finished(). A step that waits on conditions or events (kWhen, a
  // `never` span) needs every tick: the driver holds at
  // max(next_hold(), last tick + 1), and for those every tick up to it.
  int64_t next_hold() const;
  // Whether the current step must see every tick (conditions or a span).
  bool needs_every_tick() const;
  // Advances with the snapshot of tick s.tick (>= next_hold()); returns
  // the actions to send now.
  std::vector<Action> at(const Snapshot& s);

  bool finished() const { return done_ || failure_.has_value(); }
  bool passed() const { return done_ && !failure_; }
  const std::optional<Failure>& failure() const { return failure_; }
  // Steps completed so far.
  size_t steps_done() const { return index_; }
  // Why the timeline is still waiting, for a failure when the match ends
  // first or the wall timeout passes.
  Failure waiting(int64_t tick) const;

 private:
  std::string step_name(size_t i) const;
  void fail(int line, int64_t tick, const std::string& message);
  void advance(int64_t tick, bool sent_actions);

  const Scenario& scenario_;
  size_t index_ = 0;
  int64_t start_tick_ = -1;     // S of the current step
  int64_t earliest_ = 0;        // kNow's T
  bool in_span_ = false;
  int64_t span_from_ = 0, span_to_ = 0;
  bool done_ = false;
  std::optional<Failure> failure_;
};

}  // namespace legged::launch::scenario
