#include "robot/behaviour/planning/path_wrap.h"

#include <cmath>
#include <optional>

namespace legged::robot::behaviour::planning {
namespace {

struct Blocker {
  size_t segment = 0;
  size_t cluster = 0;
};

// The first segment that enters a hull, and the hull it enters first.
std::optional<Blocker> first_blocker(const std::vector<Vec2>& path, const std::vector<ObstacleCluster>& clusters) {
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    std::optional<Blocker> best;
    double best_t = 2.0;
    for (size_t c = 0; c < clusters.size(); ++c) {
      if (!segment_enters(clusters[c].hull, path[s], path[s + 1])) continue;
      const double t = entry_parameter(clusters[c].hull, path[s], path[s + 1]);
      if (t < best_t) {
        best_t = t;
        best = Blocker{s, c};
      }
    }
    if (best) return best;
  }
  return std::nullopt;
}

// The hull vertices from the tangent at a to the tangent at b, going round
// on `side`; empty when a or b is inside the hull.
std::vector<Vec2> way_round(const ConvexPolygon& hull, const Vec2& a, const Vec2& b, Side side) {
  const std::optional<int> first = tangent_vertex(hull, a, side, true);
  const std::optional<int> last = tangent_vertex(hull, b, side, false);
  if (!first || !last) return {};
  const int n = static_cast<int>(hull.size());
  // Passing on the left of an obstacle turns clockwise round it: down the
  // counter-clockwise vertex order.
  const int step = side == Side::kLeft ? n - 1 : 1;
  std::vector<Vec2> chain;
  for (int k = *first;; k = (k + step) % n) {
    chain.push_back(hull[k]);
    if (k == *last || static_cast<int>(chain.size()) > n) break;
  }
  return chain;
}

// Inside or on the border; a flat triangle encloses nothing.
bool point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  if (std::abs((b - a).cross(c - a)) < kGeometryEpsM) return false;
  const double d1 = (b - a).cross(p - a), d2 = (c - b).cross(p - b), d3 = (a - c).cross(p - c);
  const bool has_neg = d1 < 0 || d2 < 0 || d3<0, has_pos = d1> 0 || d2 > 0 || d3 > 0;
  return !(has_neg && has_pos);
}

bool shortcut_allowed(const Vec2& a, const Vec2& v, const Vec2& b, const std::vector<ObstacleCluster>& clusters,
                      const std::vector<Vec2>& obstacles) {
  for (const ObstacleCluster& c : clusters) {
    if (segment_enters(c.hull, a, b)) return false;
  }
  // Cutting the corner must not sweep an obstacle to the path's other side.
  for (const Vec2& o : obstacles) {
    if (point_in_triangle(o, a, v, b)) return false;
  }
  return true;
}

void pull_string(std::vector<Vec2>* path, const std::vector<ObstacleCluster>& clusters,
                 const std::vector<Vec2>& obstacles) {
  // After a removal only the corner before it can have become removable.
  for (size_t i = 1; i + 1 < path->size();) {
    if (shortcut_allowed((*path)[i - 1], (*path)[i], (*path)[i + 1], clusters, obstacles)) {
      path->erase(path->begin() + static_cast<std::ptrdiff_t>(i));
      if (i > 1) --i;
    } else {
      ++i;
    }
  }
}

}  // namespace

std::vector<Vec2> wrap_path(const Vec2& start, const Vec2& goal, const std::vector<ObstacleCluster>& clusters,
                            const std::vector<Vec2>& obstacles, const std::vector<Side>& cluster_sides) {
  std::vector<Vec2> path = {start, goal};
  // Each wrap settles one hull for one segment; more than a few rounds per
  // hull means the sides asked for cannot be honoured together.
  const size_t max_wraps = 8 * (clusters.size() + 1);
  for (size_t wraps = 0;; ++wraps) {
    const std::optional<Blocker> blocker = first_blocker(path, clusters);
    if (!blocker) break;
    if (wraps == max_wraps) return {};
    const std::vector<Vec2> chain = way_round(clusters[blocker->cluster].hull, path[blocker->segment],
                                              path[blocker->segment + 1], cluster_sides[blocker->cluster]);
    if (chain.empty()) return {};
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(blocker->segment + 1), chain.begin(), chain.end());
  }
  pull_string(&path, clusters, obstacles);
  return path;
}

double path_length_m(const std::vector<Vec2>& path) {
  double length_m = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) length_m += (path[i + 1] - path[i]).norm();
  return length_m;
}

}  // namespace legged::robot::behaviour::planning
