// A RefereeCore driven tick by tick with a truth the test edits between
// steps; robots start spread out (no fouls) and the ball at the centre.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "referee/rules/referee_core.h"

namespace legged::referee::testing {

inline RulesDef quick_rules() {
  RulesDef r;
  r.half_s = 100.0;  // 2500 ticks
  r.ready_s = 0.4;   // 10 ticks
  r.set_s = 0.2;     // 5 ticks
  r.goal_celebration_s = 0.2;
  r.inactive_after_ticks = 5;
  return r;
}

class TestMatch {
 public:
  explicit TestMatch(const RulesDef& rules) : core_(rules, field_, "unsw", "cmu") {
    // Red in -x, blue in +x, well apart from each other and the regions.
    const double ys[3] = {0.6, 0.0, -0.6};
    for (int p = 0; p < 3; ++p) {
      truth_.robots[p].pose = {-0.5, ys[p], 0.0};
      truth_.robots[3 + p].pose = {0.5, ys[p], 3.14159};
    }
  }

  RefereeStep step(const std::vector<RefereeOrder>& orders = {}) {
    truth_.tick = next_tick_++;
    RefereeStep s = core_.step(truth_, orders);
    for (const GameEvent& e : s.events) EXPECT_EQ(e.tick, truth_.tick) << referee_event_type_name(e.type);
    for (const ControlRequest& c : s.controls) {
      // The world applies the placements before the next truth.
      if (c.kind == ControlKind::kPlaceRobot) truth_.robots[c.robot_wire_id].pose = c.pose;
      if (c.kind == ControlKind::kPlaceBall) truth_.ball_m = c.pose.position();
      if (c.kind == ControlKind::kSetActive) truth_.robots[c.robot_wire_id].active = c.active;
    }
    return s;
  }
  RefereeStep order(const std::string& id, const std::string& verb, std::vector<std::string> args = {},
                    const std::string& reason = "") {
    return step({RefereeOrder{id, verb, std::move(args), reason}});
  }
  RefereeStep step_until(PlayState want, int limit = 10000) {
    for (int i = 0; i < limit; ++i) {
      RefereeStep s = step();
      if (s.state.state == want) return s;
    }
    ADD_FAILURE() << "never reached " << play_state_name(want);
    return {};
  }
  TruthView& truth() { return truth_; }
  RefereeCore& core() { return core_; }
  const FieldModel& field() const { return field_; }
  int64_t next_tick() const { return next_tick_; }

 private:
  FieldModel field_;
  RefereeCore core_;
  TruthView truth_;
  int64_t next_tick_ = 0;
};

inline const GameEvent* find_event(const RefereeStep& s, RefereeEventType type) {
  auto it = std::find_if(s.events.begin(), s.events.end(), [&](const GameEvent& e) { return e.type == type; });
  return it == s.events.end() ? nullptr : &*it;
}
inline int count_events(const RefereeCore& core, RefereeEventType type) {
  return static_cast<int>(std::count_if(core.events().begin(), core.events().end(),
                                        [&](const GameEvent& e) { return e.type == type; }));
}
inline std::vector<ControlRequest> controls_of(const RefereeStep& s, ControlKind k) {
  std::vector<ControlRequest> out;
  for (const auto& c : s.controls) {
    if (c.kind == k) out.push_back(c);
  }
  return out;
}

}  // namespace legged::referee::testing
