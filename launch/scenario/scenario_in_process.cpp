#include "launch/scenario/scenario_in_process.h"

#include <algorithm>

namespace legged::launch::scenario {

namespace msg = legged::msg;

InProcessScenario::InProcessScenario(const Scenario& scenario) : scenario_(scenario), timeline_(scenario) {}

std::vector<referee::RefereeOrder> InProcessScenario::to_orders(const std::vector<Action>& actions) {
  std::vector<referee::RefereeOrder> out;
  for (const Action& a : actions) {
    if (a.kind != ActionKind::kRef) continue;  // refused by the parser in an in-process scenario
    // Bounded as a RefereeCommand sample is (idl/referee.idl).
    referee::RefereeOrder o;
    o.command_id = a.id.substr(0, 64);
    o.verb = a.verb.substr(0, 32);
    for (const std::string& s : a.args) o.args.push_back(s.substr(0, 64));
    o.reason = a.reason.substr(0, 128);
    out.push_back(std::move(o));
  }
  return out;
}

// The referee's new events and answers as the RefereeEvents a DDS monitor
// sees, in the order the referee sends them: a tick's events, then its answers.
void InProcessScenario::take_events(const referee::RefereeCore& core) {
  const auto& events = core.events();
  const auto& answers = core.answers();
  size_t e = events_taken_, a = answers_taken_;
  while (e < events.size() || a < answers.size()) {
    const int64_t next_event = e < events.size() ? events[e].tick : INT64_MAX;
    const int64_t next_answer = a < answers.size() ? answers[a].tick : INT64_MAX;
    if (next_event <= next_answer) {
      const referee::GameEvent& g = events[e++];
      events_.push_back({g.tick, "", g.type, true, g.detail.substr(0, 256), g.robots});
    } else {
      const referee::OrderAnswer& o = answers[a++];
      events_.push_back({o.tick, o.command_id.substr(0, 64), answer_event_type(o.applied), o.applied,
                         o.detail.substr(0, 256), o.robots});
    }
  }
  events_taken_ = e;
  answers_taken_ = a;
}

std::vector<referee::RefereeOrder> InProcessScenario::orders(const engine::OrderView& view) {
  take_events(*view.referee);
  if (!started_) {
    // The initial placement, applied at tick 0 (before any hold).
    started_ = true;
    hold_ = std::max<int64_t>(0, timeline_.next_hold());
    return to_orders(timeline_.start());
  }
  const int64_t t = view.tick - 1;  // the tick the referee has just left
  if (ended_ || t < hold_ || !view.game) return {};
  Snapshot snap;
  snap.tick = t;
  snap.game = *view.game;
  const msg::WorldTruth& truth = *view.truth;
  snap.ball_m = Vec2{truth.ball_x_m(), truth.ball_y_m()};
  if (truth.ball_in_goal() == msg::GOAL_YELLOW) snap.ball_in_goal = GoalColour::kYellow;
  if (truth.ball_in_goal() == msg::GOAL_BLUE) snap.ball_in_goal = GoalColour::kBlue;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.robot_id() < kMaxRobots) {
      snap.robots[r.robot_id()] = Pose2D{r.pose().x_m(), r.pose().y_m(), r.pose().heading_rad()};
    }
  }
  snap.events = &events_;
  snap.belief = [&view](RobotId id) -> std::optional<Pose2D> { return view.outputs[id.wire()]->belief.pose; };
  last_tick_ = t;
  std::vector<referee::RefereeOrder> out = to_orders(timeline_.at(snap));
  if (timeline_.finished()) {
    ended_ = true;
    if (scenario_.end == EndKind::kFinish || !timeline_.passed()) {
      out.push_back({"scenario/end", "state", {"finished"}, ""});
    }
    return out;
  }
  hold_ = timeline_.needs_every_tick() ? hold_ + 1 : std::max(timeline_.next_hold(), hold_ + 1);
  return out;
}

}  // namespace legged::launch::scenario
