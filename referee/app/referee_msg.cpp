#include "referee/app/referee_msg.h"

#include <cmath>

namespace legged::referee {

namespace msg = legged::msg;

TruthView to_truth_view(const msg::WorldTruth& m, bool* valid) {
  TruthView v;
  v.tick = m.tick();
  v.ball_m = {m.ball_x_m(), m.ball_y_m()};
  *valid = std::isfinite(m.ball_x_m()) && std::isfinite(m.ball_y_m());
  if (m.ball_in_goal() == msg::GOAL_YELLOW) v.ball_in_goal = GoalColour::kYellow;
  if (m.ball_in_goal() == msg::GOAL_BLUE) v.ball_in_goal = GoalColour::kBlue;
  for (const auto& r : m.robots()) {
    if (r.robot_id() >= kMaxRobots) {
      *valid = false;
      continue;
    }
    auto& rv = v.robots[r.robot_id()];
    rv.pose = {r.pose().x_m(), r.pose().y_m(), r.pose().heading_rad()};
    rv.active = r.active();
    rv.answered = r.answered();
  }
  v.state_hash = m.state_hash();
  return v;
}

void to_event_msg(const GameEvent& e, msg::RefereeEvent* m) {
  m->command_id("");
  m->tick(static_cast<int32_t>(e.tick));
  m->type(referee_event_type_name(e.type));
  m->accepted(true);
  m->detail(e.detail.substr(0, 256));
  m->robot_ids().clear();
  for (int r : e.robots) {
    if (m->robot_ids().size() < 6) m->robot_ids().push_back(static_cast<uint16_t>(r));
  }
}

void to_answer_msg(const OrderAnswer& a, msg::RefereeEvent* m) {
  m->command_id(a.command_id.substr(0, 64));
  m->tick(static_cast<int32_t>(a.tick));
  m->type(referee_event_type_name(answer_event_type(a.applied)));
  m->accepted(a.applied);
  m->detail(a.detail.substr(0, 256));
  m->robot_ids().clear();
  for (int r : a.robots) {
    if (m->robot_ids().size() < 6) m->robot_ids().push_back(static_cast<uint16_t>(r));
  }
}

RefereeOrder to_order(const msg::RefereeCommand& c) {
  RefereeOrder o;
  o.command_id = c.command_id();
  o.verb = c.verb();
  o.args.assign(c.args().begin(), c.args().end());
  o.reason = c.reason();
  return o;
}

}  // namespace legged::referee
