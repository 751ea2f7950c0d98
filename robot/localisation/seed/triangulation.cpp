#include "robot/localisation/seed/triangulation.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::localisation {

std::optional<Pose2D> triangulate(const LandmarkFix& a, const LandmarkFix& b) {
  const Vec2 ab = b.position_m - a.position_m;
  const double base_m = ab.norm();
  if (base_m < 1e-6 || a.distance_m <= 0.0 || b.distance_m <= 0.0) return std::nullopt;
  const Vec2 u = ab * (1.0 / base_m);
  const Vec2 n{-u.y, u.x};
  // Distance along the base from a to the chord, clamped so that circles
  // which miss each other meet at their closest approach.
  double along = (a.distance_m * a.distance_m - b.distance_m * b.distance_m + base_m * base_m) / (2.0 * base_m);
  along = std::clamp(along, -a.distance_m, a.distance_m);
  const double across = std::sqrt(std::max(0.0, a.distance_m * a.distance_m - along * along));
  const Vec2 foot = a.position_m + u * along;

  const double measured_diff = normalize_angle_rad(a.bearing_rad - b.bearing_rad);
  std::optional<Pose2D> best;
  double best_err = 1e9;
  for (const double side : {1.0, -1.0}) {
    const Vec2 p = foot + n * (side * across);
    const double to_a = (a.position_m - p).angle_rad();
    const double to_b = (b.position_m - p).angle_rad();
    const double err = std::abs(normalize_angle_rad((to_a - to_b) - measured_diff));
    if (err < best_err) {
      best_err = err;
      // Circular mean of the two heading estimates.
      const double h1 = to_a - a.bearing_rad, h2 = to_b - b.bearing_rad;
      const double h = std::atan2(std::sin(h1) + std::sin(h2), std::cos(h1) + std::cos(h2));
      best = Pose2D{p.x, p.y, normalize_angle_rad(h)};
    }
  }
  return best;
}

bool well_conditioned(const LandmarkFix& a, const LandmarkFix& b, double min_separation_rad) {
  const double min_sep = std::clamp(min_separation_rad, 0.0, kPi / 2.0);
  return std::abs(std::sin(a.bearing_rad - b.bearing_rad)) >= std::sin(min_sep);
}

TriangulationResiduals triangulation_residuals(const LandmarkFix& a, const LandmarkFix& b, const Pose2D& fix) {
  TriangulationResiduals r;
  for (const LandmarkFix* l : {&a, &b}) {
    const Vec2 rel = fix.to_relative(l->position_m);
    r.distance_m = std::max(r.distance_m, std::abs(rel.norm() - l->distance_m));
    r.bearing_rad = std::max(r.bearing_rad, std::abs(normalize_angle_rad(rel.angle_rad() - l->bearing_rad)));
  }
  return r;
}

}  // namespace legged::robot::localisation
