#include "teamcomm/dds/team_msg.h"

namespace legged::teamcomm {

namespace {

bool refuse(MessageFault* fault, std::string cause, std::string detail) {
  if (fault) *fault = MessageFault{std::move(cause), std::move(detail)};
  return false;
}

}  // namespace

bool from_team_message(const legged::msg::TeamMessage& m, TeamReport* out, MessageFault* fault) {
  const auto id = RobotId::from_wire(m.robot_id());
  if (!id) return refuse(fault, "robot id out of range", "robot id " + std::to_string(m.robot_id()) + " is not 0..5");
  const std::string who = "robot " + std::to_string(m.robot_id()) + " (" + id->name() + ") at tick " +
                          std::to_string(m.tick());
  if (m.team() > 1) {
    return refuse(fault, "unknown team", who + ": team " + std::to_string(m.team()) + " is not 0 (red) or 1 (blue)");
  }
  if (static_cast<TeamColour>(m.team()) != id->team) {
    return refuse(fault, "team mismatch",
                  who + ": team field says " + team_colour_name(static_cast<TeamColour>(m.team())));
  }
  TeamReport r;
  r.sender = *id;
  r.tick = m.tick();
  r.pose = {m.pose().x_m(), m.pose().y_m(), m.pose().heading_rad()};
  r.pose_confidence = m.pose_confidence();
  r.ball_known = m.ball_known();
  r.ball_m = {m.ball_x_m(), m.ball_y_m()};
  r.ball_confidence = m.ball_confidence();
  r.ball_age_s = m.ball_age_s();
  r.role = static_cast<Role>(m.role());
  r.intention = static_cast<Intention>(m.intention());
  *out = r;
  return true;
}

void to_team_message(const TeamReport& r, legged::msg::TeamMessage* m) {
  m->robot_id(r.sender.wire());
  m->tick(static_cast<int32_t>(r.tick));
  m->team(static_cast<uint8_t>(r.sender.team));
  m->pose().x_m(r.pose.x_m);
  m->pose().y_m(r.pose.y_m);
  m->pose().heading_rad(r.pose.heading_rad);
  m->pose_confidence(static_cast<float>(r.pose_confidence));
  m->ball_known(r.ball_known);
  m->ball_x_m(r.ball_m.x);
  m->ball_y_m(r.ball_m.y);
  m->ball_confidence(static_cast<float>(r.ball_confidence));
  m->ball_age_s(static_cast<float>(r.ball_age_s));
  m->role(static_cast<uint8_t>(r.role));
  m->intention(static_cast<uint8_t>(r.intention));
}

}  // namespace legged::teamcomm
