// The planner's obstacles: each clearance circle as its circumscribed
// polygon, obstacles whose polygons overlap merged into one cluster under
// the convex hull of their polygons (seed 9.2.4: "if the circles around the
// two obstacles intersect, paths heading between the two obstacles are
// removed" -- a cluster has no way through it).
//
// REQUIRES: finite obstacle centres (m), clearance_m > 0.
// PROVIDES: clusters covering every obstacle once; each hull contains the
//   clearance circle of every member; no two hulls share interior points
//   (clusters whose hulls overlap are merged until none do).
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "robot/behaviour/planning/convex_polygon.h"

namespace legged::robot::behaviour::planning {

// Sides of the polygon standing in for a clearance circle: its vertices lie
// 1/cos(pi/16) - 1 = 2 % beyond the circle.
constexpr int kCirclePolygonSides = 16;

struct ObstacleCluster {
  std::vector<int> members;  // indices into the obstacle list
  ConvexPolygon hull;        // counter-clockwise
};

// The radius of the circumscribed polygon's vertices for a clearance.
double polygon_vertex_radius_m(double clearance_m);

std::vector<ObstacleCluster> cluster_obstacles(const std::vector<Vec2>& obstacles_m, double clearance_m);

}  // namespace legged::robot::behaviour::planning
