#include "launch/view/live_bodies.h"

#include <cstdio>

#include "common/core/game_state.h"
#include "common/dds/game_msg.h"

namespace legged::launch::view {

using nlohmann::json;

json truth_body(const legged::msg::WorldTruth& t) {
  json robots = json::array();
  for (const auto& r : t.robots()) {
    robots.push_back({{"id", r.robot_id()}, {"x_m", r.pose().x_m()}, {"y_m", r.pose().y_m()},
                      {"heading_rad", r.pose().heading_rad()}, {"active", r.active()}, {"answered", r.answered()}});
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(t.state_hash()));
  return {{"tick", t.tick()},          {"sim_time_s", t.sim_time_s()},
          {"ball", {t.ball_x_m(), t.ball_y_m()}}, {"ball_velocity", {t.ball_vx_mps(), t.ball_vy_mps()}},
          {"robots", robots},          {"paused", t.paused()},
          {"state_hash", hash}};
}

json game_body(const legged::msg::GameState& m) {
  GameState g;
  if (!from_msg(m, &g)) return nullptr;
  json teams = json::array();
  for (const auto& t : g.teams) {
    teams.push_back({{"name", t.name}, {"score", t.score}, {"attacks_yellow", t.attacks_yellow},
                     {"penalized", t.penalized}, {"active", t.active}});
  }
  return {{"tick", g.tick}, {"revision", g.revision}, {"state", play_state_name(g.state)}, {"half", g.half},
          {"half_remaining_s", g.half_remaining_s}, {"kickoff_team", team_colour_name(g.kickoff_team)},
          {"paused", g.paused}, {"teams", teams}};
}

json event_body(const legged::msg::RefereeEvent& e) {
  json robots = json::array();
  for (auto id : e.robot_ids()) robots.push_back(id);
  return {{"tick", e.tick()}, {"type", std::string(e.type())}, {"detail", std::string(e.detail())}, {"robots", robots}};
}

json status_body(const legged::msg::RobotStatus& s) {
  return {{"tick", s.tick()},
          {"id", s.robot_id()},
          {"belief",
           {{"x_m", s.belief_pose().x_m()},
            {"y_m", s.belief_pose().y_m()},
            {"heading_rad", s.belief_pose().heading_rad()},
            {"confidence", s.pose_confidence()}}},
          {"ball_known", s.ball_known()},
          {"ball", {s.ball_x_m(), s.ball_y_m()}},
          {"ball_confidence", s.ball_confidence()},
          {"skill", std::string(s.skill())}};
}

}  // namespace legged::launch::view
