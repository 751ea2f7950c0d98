#include "launch/view/live_bodies.h"

#include "common/core/game_state.h"
#include "common/dds/game_msg.h"
#include "common/matchlog/wire_bodies.h"

namespace legged::launch::view {

using nlohmann::json;

json game_body(const legged::msg::GameState& m) {
  GameState g;
  if (!from_msg(m, &g)) return nullptr;
  return matchlog::game_object(g);
}

json event_body(const legged::msg::RefereeEvent& e) {
  json robots = json::array();
  for (auto id : e.robot_ids()) robots.push_back(id);
  return {{"tick", e.tick()}, {"type", std::string(e.type())}, {"detail", std::string(e.detail())}, {"robots", robots}};
}

}  // namespace legged::launch::view
