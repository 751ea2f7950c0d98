#include "robot/behaviour/planning/convex_polygon.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::behaviour::planning {
namespace {

double length(const Vec2& v) { return std::sqrt(v.dot(v)); }

// Signed distance of p from the supporting line of edge i, positive inside.
// (sqrt, not hypot: this is the planner's innermost loop.)
double inside_distance(const ConvexPolygon& poly, size_t i, const Vec2& p) {
  const Vec2& a = poly[i];
  const Vec2 e = poly[(i + 1) % poly.size()] - a;
  return e.cross(p - a) / std::sqrt(e.dot(e));
}

// Whether the segment's bounding box misses the polygon's: then it cannot
// enter it, and most segments are far from most obstacles.
bool boxes_apart(const ConvexPolygon& poly, const Vec2& a, const Vec2& b) {
  double lo_x = poly[0].x, hi_x = poly[0].x, lo_y = poly[0].y, hi_y = poly[0].y;
  for (const Vec2& v : poly) {
    lo_x = std::min(lo_x, v.x);
    hi_x = std::max(hi_x, v.x);
    lo_y = std::min(lo_y, v.y);
    hi_y = std::max(hi_y, v.y);
  }
  return std::max(a.x, b.x) <= lo_x || std::min(a.x, b.x) >= hi_x || std::max(a.y, b.y) <= lo_y ||
         std::min(a.y, b.y) >= hi_y;
}

// The stretch [t0, t1] of a-b deeper than kGeometryEpsM inside (Cyrus-Beck
// clipping against every edge's half-plane); empty when t0 >= t1.
std::pair<double, double> inside_interval(const ConvexPolygon& poly, const Vec2& a, const Vec2& b) {
  if (boxes_apart(poly, a, b)) return {1.0, 0.0};
  double t0 = 0.0, t1 = 1.0;
  for (size_t i = 0; i < poly.size() && t0 < t1; ++i) {
    const double da = inside_distance(poly, i, a) - kGeometryEpsM;
    const double db = inside_distance(poly, i, b) - kGeometryEpsM;
    if (da <= 0.0 && db <= 0.0) return {1.0, 0.0};
    if (da <= 0.0) {
      t0 = std::max(t0, da / (da - db));
    } else if (db <= 0.0) {
      t1 = std::min(t1, da / (da - db));
    }
  }
  return {t0, t1};
}

}  // namespace

ConvexPolygon circumscribed_polygon(const Vec2& centre_m, double radius_m, int sides) {
  ConvexPolygon poly;
  poly.reserve(static_cast<size_t>(sides));
  const double vertex_radius_m = radius_m / std::cos(kPi / sides);
  for (int k = 0; k < sides; ++k) {
    poly.push_back(centre_m + Vec2::from_polar(vertex_radius_m, 2.0 * kPi * k / sides));
  }
  return poly;
}

ConvexPolygon convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(
      std::unique(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }),
      points.end());
  if (points.size() < 3) return points;
  // Andrew's monotone chain: lower then upper hull, each turning left.
  ConvexPolygon hull(2 * points.size());
  size_t k = 0;
  auto turns_left = [&](const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).cross(b - o) > 0.0; };
  for (const Vec2& p : points) {
    while (k >= 2 && !turns_left(hull[k - 2], hull[k - 1], p)) --k;
    hull[k++] = p;
  }
  const size_t lower = k + 1;
  for (size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && !turns_left(hull[k - 2], hull[k - 1], points[i])) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool strictly_inside(const ConvexPolygon& poly, const Vec2& p) {
  if (poly.size() < 3) return false;
  for (size_t i = 0; i < poly.size(); ++i) {
    if (inside_distance(poly, i, p) <= kGeometryEpsM) return false;
  }
  return true;
}

bool segment_enters(const ConvexPolygon& poly, const Vec2& a, const Vec2& b) {
  if (poly.size() < 3) return false;
  const auto [t0, t1] = inside_interval(poly, a, b);
  return t1 - t0 > 1e-12;
}

double entry_parameter(const ConvexPolygon& poly, const Vec2& a, const Vec2& b) {
  return inside_interval(poly, a, b).first;
}

bool polygons_overlap(const ConvexPolygon& a, const ConvexPolygon& b) {
  for (size_t i = 0; i < a.size(); ++i) {
    if (segment_enters(b, a[i], a[(i + 1) % a.size()])) return true;
  }
  for (size_t i = 0; i < b.size(); ++i) {
    if (segment_enters(a, b[i], b[(i + 1) % b.size()])) return true;
  }
  // One inside the other without crossing edges.
  return (!a.empty() && strictly_inside(b, a[0])) || (!b.empty() && strictly_inside(a, b[0]));
}

std::optional<int> tangent_vertex(const ConvexPolygon& poly, const Vec2& p, Side side, bool leaving) {
  if (poly.size() < 3 || strictly_inside(poly, p)) return std::nullopt;
  // Leaving with the polygon on the walker's right (kLeft) means every
  // vertex is right of the ray p->V; arriving, every vertex is left of the
  // ray p->V drawn back from the arrival point. kRight mirrors both.
  const bool want_right = (side == Side::kLeft) == leaving;
  auto is_tangent = [&](size_t i) {
    const Vec2 to_v = poly[i] - p;
    const double dist = length(to_v);
    if (dist < kGeometryEpsM) return false;
    const Vec2 dir = to_v * (1.0 / dist);
    for (size_t j = 0; j < poly.size(); ++j) {
      const double c = dir.cross(poly[j] - p);
      if (want_right ? c > kGeometryEpsM : c < -kGeometryEpsM) return false;
    }
    return true;
  };
  // One sweep finds the extreme vertex as seen from p (the polygon spans
  // less than half a turn from outside it); of collinear ones the nearest.
  std::optional<size_t> sweep;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2 to_v = poly[i] - p;
    if (length(to_v) < kGeometryEpsM) continue;
    if (!sweep) {
      sweep = i;
      continue;
    }
    const Vec2 to_best = poly[*sweep] - p;
    const double c = to_best.cross(to_v) / length(to_best);
    const bool beyond = want_right ? c > kGeometryEpsM : c < -kGeometryEpsM;
    const bool level_nearer = std::abs(c) <= kGeometryEpsM && to_v.dot(to_best) > 0.0 && length(to_v) < length(to_best);
    if (beyond || level_nearer) sweep = i;
  }
  if (sweep && is_tangent(*sweep)) return static_cast<int>(*sweep);
  // Degenerate views (p on an edge, where the polygon spans exactly half a
  // turn): check every vertex.
  std::optional<int> best;
  double best_dist = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const double dist = length(poly[i] - p);
    if (is_tangent(i) && (!best || dist < best_dist)) {
      best = static_cast<int>(i);
      best_dist = dist;
    }
  }
  return best;
}

}  // namespace legged::robot::behaviour::planning
