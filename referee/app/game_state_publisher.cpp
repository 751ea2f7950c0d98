#include "referee/app/game_state_publisher.h"

#include "common/dds/game_msg.h"

namespace legged::referee {

namespace msg = legged::msg;

namespace {

void to_control_msg(const ControlRequest& c, uint32_t seq, int64_t tick, msg::WorldControl* m) {
  m->game_revision(0);
  m->seq(seq);
  m->tick(static_cast<int32_t>(tick));
  switch (c.kind) {
    case ControlKind::kPlaceRobot: m->type(msg::CONTROL_PLACE_ROBOT); break;
    case ControlKind::kPlaceBall: m->type(msg::CONTROL_PLACE_BALL); break;
    case ControlKind::kPause: m->type(msg::CONTROL_PAUSE); break;
    case ControlKind::kResume: m->type(msg::CONTROL_RESUME); break;
    case ControlKind::kSetActive: m->type(msg::CONTROL_SET_ACTIVE); break;
    case ControlKind::kEnd: m->type(msg::CONTROL_END); break;
  }
  m->robot_id(static_cast<uint16_t>(c.robot_wire_id));
  m->pose().x_m(c.pose.x_m);
  m->pose().y_m(c.pose.y_m);
  m->pose().heading_rad(c.pose.heading_rad);
  m->active(c.active);
}

}  // namespace

bool GameStatePublisher::send_control(const msg::WorldControl& m) {
  last_tick_controls_.push_back(m);
  return !live_ || sink_.write(m);
}

bool GameStatePublisher::control(const ControlRequest& c, int64_t tick) {
  msg::WorldControl m;
  to_control_msg(c, ++seq_, tick, &m);
  return send_control(m);
}

bool GameStatePublisher::tick_done(int64_t tick) {
  msg::WorldControl m;
  m.seq(++seq_);
  m.tick(static_cast<int32_t>(tick));
  m.type(msg::CONTROL_TICK_DONE);
  m.game_revision(revision_);
  return send_control(m);
}

bool GameStatePublisher::maybe_publish_state(const GameState& g, int64_t tick) {
  if (tick - last_published_tick_ >= kClockRefreshTicks || !same_except_clock(g, last_)) return publish_state(g, tick);
  return true;
}

bool GameStatePublisher::publish_state(GameState g, int64_t tick) {
  g.revision = ++revision_;
  g.tick = tick;
  g.last_control_seq = seq_;
  last_ = g;
  last_published_tick_ = tick;
  msg::GameState m;
  to_msg(g, &m);
  recent_states_.push_back(m);
  while (recent_states_.size() > kRecentStates) recent_states_.pop_front();
  return !live_ || sink_.write(m);
}

bool GameStatePublisher::republish_last_tick() {
  bool ok = true;
  for (const msg::WorldControl& m : last_tick_controls_) ok = sink_.write(m) && ok;
  return ok;
}

bool GameStatePublisher::republish_recent_states() {
  bool ok = true;
  for (const msg::GameState& m : recent_states_) ok = sink_.write(m) && ok;
  return ok;
}

bool GameStatePublisher::same_except_clock(const GameState& a, const GameState& b) {
  if (a.state != b.state || a.half != b.half || a.kickoff_team != b.kickoff_team || a.paused != b.paused) {
    return false;
  }
  for (int i = 0; i < 2; ++i) {
    const TeamGameState &x = a.teams[i], &y = b.teams[i];
    if (x.score != y.score || x.attacks_yellow != y.attacks_yellow || x.penalized != y.penalized ||
        x.active != y.active || x.name != y.name) {
      return false;
    }
  }
  return true;
}

}  // namespace legged::referee
