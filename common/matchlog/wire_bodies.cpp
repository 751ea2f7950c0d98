// The log bodies of wire samples (contract in wire_bodies.h).
#include "common/matchlog/wire_bodies.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/core/hash.h"

namespace legged::matchlog {

using nlohmann::json;

double log_number(double v) {
  const auto f = static_cast<float>(v);
  if (!std::isfinite(v) || static_cast<double>(f) != v) return v;
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf - 1, f);
  *r.ptr = '\0';
  return std::strtod(buf, nullptr);
}

json truth_body(const legged::msg::WorldTruth& t) {
  json robots = json::array();
  for (const auto& r : t.robots()) {
    robots.push_back({{"id", r.robot_id()},
                      {"x_m", log_number(r.pose().x_m())},
                      {"y_m", log_number(r.pose().y_m())},
                      {"heading_rad", log_number(r.pose().heading_rad())},
                      {"active", r.active()},
                      {"answered", r.answered()}});
  }
  return {{"tick", t.tick()},
          {"sim_time_s", t.sim_time_s()},
          {"ball", {log_number(t.ball_x_m()), log_number(t.ball_y_m())}},
          {"ball_velocity", {log_number(t.ball_vx_mps()), log_number(t.ball_vy_mps())}},
          {"robots", robots},
          {"paused", t.paused()},
          {"state_hash", hex64(t.state_hash())}};
}

json game_object(const GameState& g) {
  json teams = json::array();
  for (const auto& t : g.teams) {
    teams.push_back({{"name", t.name}, {"score", t.score}, {"attacks_yellow", t.attacks_yellow},
                     {"penalized", t.penalized}, {"active", t.active}});
  }
  return {{"tick", g.tick}, {"revision", g.revision}, {"state", play_state_name(g.state)}, {"half", g.half},
          {"half_remaining_s", g.half_remaining_s}, {"kickoff_team", team_colour_name(g.kickoff_team)},
          {"paused", g.paused}, {"teams", teams}};
}

json robot_status_body(const legged::msg::RobotStatus& s) {
  const json belief = {{"x_m", log_number(s.belief_pose().x_m())},
                       {"y_m", log_number(s.belief_pose().y_m())},
                       {"heading_rad", log_number(s.belief_pose().heading_rad())},
                       {"confidence", log_number(s.pose_confidence())}};
  return {{"tick", s.tick()},
          {"id", s.robot_id()},
          {"belief", belief},
          {"ball_known", s.ball_known()},
          {"ball", {log_number(s.ball_x_m()), log_number(s.ball_y_m())}},
          {"ball_confidence", log_number(s.ball_confidence())},
          {"skill", std::string(s.skill().c_str())}};
}

}  // namespace legged::matchlog
