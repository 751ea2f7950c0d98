// The referee's part of the lockstep tick (docs/architecture.md), the same
// in the referee process and in the in-process match (engine/):
//
//   REQUIRES: WorldTruth(t) (as the sample and its TruthView) and the
//             operator orders taken with it;
//   PROVIDES: the core's decision (rule()), then, into the DecisionSink,
//             the tick's WorldControls with consecutive seqs, the GameState
//             when it changed, and the TICK_DONE(t) that closes the tick
//             (publish()); the MatchRecord sees every tick.
//
// start() is the prelude before tick 0: GameState revision 1 and
// TICK_DONE(-1). Events and answers are the caller's to send (the process
// sends them as RefereeEvents; a replay sends nothing).
//
// Ownership: the sink and the record are borrowed and must outlive this.
// Not thread-safe: one thread drives it.
#pragma once

#include <string>
#include <vector>

#include "common/field/field_model.h"
#include "referee/app/game_state_publisher.h"
#include "referee/app/match_record.h"
#include "referee/rules/referee_core.h"
#include "world.h"

namespace legged::referee {

class RefereeTick {
 public:
  RefereeTick(const RulesDef& rules, const FieldModel& field, const std::string& home, const std::string& away,
              DecisionSink& sink, MatchRecord& record)
      : core_(rules, field, home, away), publisher_(sink), record_(record) {}

  // The prelude: false when the sink refused a sample.
  bool start() { return publisher_.publish_state(core_.state(), -1) && publisher_.tick_done(-1); }

  RefereeStep rule(const TruthView& truth, const std::vector<RefereeOrder>& orders) {
    return core_.step(truth, orders);
  }

  // False when the sink refused a sample (the rest is still sent).
  bool publish(const legged::msg::WorldTruth& m, const TruthView& truth, const RefereeStep& step);

  RefereeCore& core() { return core_; }
  const RefereeCore& core() const { return core_; }
  GameStatePublisher& publisher() { return publisher_; }

 private:
  RefereeCore core_;
  GameStatePublisher publisher_;
  MatchRecord& record_;
};

}  // namespace legged::referee
