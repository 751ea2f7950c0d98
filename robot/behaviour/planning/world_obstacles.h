// The obstacle map (seed 9.2.4) as the planner takes it: the world model's
// known obstacles (robot/localisation: each sighting blended in with
// learning rate 1/sqrt(n)) as field points.
//
// REQUIRES: a WorldState. PROVIDES: the field positions of its known,
// finite obstacles, red-marked first. Pure.
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::behaviour::planning {

std::vector<Vec2> known_obstacles_m(const WorldState& world);

}  // namespace legged::robot::behaviour::planning
