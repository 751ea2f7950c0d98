// One candidate path of the planner: the shortest polyline (over the
// clusters' hull vertices) from a start to a goal that passes every
// obstacle cluster on a given side.
//
// REQUIRES: start and goal not strictly inside any hull; one Side per
//           cluster; the clusters of obstacle_clusters.h.
// PROVIDES: wrap_path(): the polyline start, v1, ..., goal, or empty when
//   the clusters cannot be passed on those sides (a hull vertex the path
//   would need lies inside another hull, or the wrapping does not settle).
//   The path touches hulls only at vertices and along edges, never enters
//   one. Method: start with the straight segment; while a segment enters a
//   hull, replace it by the way round that hull on its side (tangent from
//   the segment's start, hull vertices, tangent to its end); then pull the
//   string tight, dropping every vertex whose neighbours see each other
//   without a hull between them or an obstacle changing sides.
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "robot/behaviour/planning/convex_polygon.h"
#include "robot/behaviour/planning/obstacle_clusters.h"

namespace legged::robot::behaviour::planning {

std::vector<Vec2> wrap_path(const Vec2& start_m, const Vec2& goal_m, const std::vector<ObstacleCluster>& clusters,
                            const std::vector<Vec2>& obstacles_m, const std::vector<Side>& cluster_sides);

double path_length_m(const std::vector<Vec2>& path_m);

}  // namespace legged::robot::behaviour::planning
