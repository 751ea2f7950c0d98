#include "robot/behaviour/planning/obstacle_clusters.h"

#include <cmath>
#include <numeric>

namespace legged::robot::behaviour::planning {
namespace {

ConvexPolygon hull_of(const std::vector<int>& members, const std::vector<Vec2>& obstacles, double clearance_m) {
  std::vector<Vec2> points;
  for (int m : members) {
    const ConvexPolygon p = circumscribed_polygon(obstacles[m], clearance_m, kCirclePolygonSides);
    points.insert(points.end(), p.begin(), p.end());
  }
  return convex_hull(points);
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

double polygon_vertex_radius_m(double clearance_m) { return clearance_m / std::cos(kPi / kCirclePolygonSides); }

std::vector<ObstacleCluster> cluster_obstacles(const std::vector<Vec2>& obstacles, double clearance_m) {
  const int n = static_cast<int>(obstacles.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  // Polygons overlap at most where their circumcircles do.
  const double join_m = 2.0 * polygon_vertex_radius_m(clearance_m);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if ((obstacles[i] - obstacles[j]).norm() < join_m) {
        parent[find_root(parent, i)] = find_root(parent, j);
      }
    }
  }
  std::vector<ObstacleCluster> clusters;
  std::vector<int> cluster_of_root(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = find_root(parent, i);
    if (cluster_of_root[r] < 0) {
      cluster_of_root[r] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of_root[r]].members.push_back(i);
  }
  for (ObstacleCluster& c : clusters) c.hull = hull_of(c.members, obstacles, clearance_m);

  // Hulls of joined clusters can reach over a third obstacle's polygon.
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t a = 0; a < clusters.size() && !merged; ++a) {
      for (size_t b = a + 1; b < clusters.size() && !merged; ++b) {
        if (!polygons_overlap(clusters[a].hull, clusters[b].hull)) continue;
        clusters[a].members.insert(clusters[a].members.end(), clusters[b].members.begin(), clusters[b].members.end());
        clusters[a].hull = hull_of(clusters[a].members, obstacles, clearance_m);
        clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(b));
        merged = true;
      }
    }
  }
  return clusters;
}

}  // namespace legged::robot::behaviour::planning
