#include "robot/behaviour/planning/world_obstacles.h"

#include <cmath>

namespace legged::robot::behaviour::planning {

std::vector<Vec2> known_obstacles_m(const WorldState& world) {
  std::vector<Vec2> out;
  for (const ObstacleBelief& o : world.obstacles) {
    if (o.known && std::isfinite(o.field_m.x) && std::isfinite(o.field_m.y)) out.push_back(o.field_m);
  }
  return out;
}

}  // namespace legged::robot::behaviour::planning
