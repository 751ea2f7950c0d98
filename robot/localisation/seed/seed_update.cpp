#include "robot/localisation/seed/seed_update.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::localisation {
namespace {

double clamp_cf(double cf) { return std::clamp(cf, 0.0, 1000.0); }

}  // namespace

double nudge_rate(double current_cf) { return current_cf > 600.0 ? 0.4 : 1.0; }

double beacon_rate(double observed_cf, double current_cf) {
  const double b = clamp_cf(observed_cf), c = clamp_cf(current_cf);
  if (b + c <= 0.0) return 0.0;
  return b * nudge_rate(c) / (b + c);
}

Vec2 blend_position(const Vec2& current, const Vec2& perceived, double r) {
  return current * (1.0 - r) + perceived * r;
}

double blend_heading_rad(double current_rad, double perceived_rad, double r) {
  double cur = normalize_angle_rad(current_rad);
  double tmp = normalize_angle_rad(perceived_rad);
  if (cur - tmp >= kPi) {
    tmp += 2.0 * kPi;
  } else if (tmp - cur >= kPi) {
    cur += 2.0 * kPi;
  }
  double h = cur * (1.0 - r) + tmp * r;
  if (h > kPi) h -= 2.0 * kPi;
  if (h <= -kPi) h += 2.0 * kPi;
  return h;
}

std::optional<Vec2> perceived_position_from_landmark(const Vec2& landmark, double distance_m, const Vec2& current) {
  const Vec2 away = current - landmark;
  const double len = away.norm();
  if (len < 1e-9) return std::nullopt;
  return landmark + away * (std::max(distance_m, 0.0) / len);
}

double perceived_heading_rad(const Vec2& landmark, const Vec2& position, double bearing_rad) {
  return normalize_angle_rad((landmark - position).angle_rad() - bearing_rad);
}

bool landmark_consistent(const Vec2& landmark, double distance_m, double bearing_rad, const Pose2D& estimate,
                         double estimate_confidence, const LandmarkGate& gate) {
  if (estimate_confidence < gate.min_confidence) return true;
  const Vec2 rel = estimate.to_relative(landmark);
  const double expected_m = rel.norm();
  if (std::abs(distance_m - expected_m) > gate.distance_frac * expected_m + gate.distance_min_m) return false;
  return std::abs(normalize_angle_rad(bearing_rad - rel.angle_rad())) <= gate.bearing_rad;
}

GoalBoxGuess guess_unobstructed_goal_box(int width_px, int height_px, ImageEdge edge) {
  GoalBoxGuess g{static_cast<double>(width_px), static_cast<double>(height_px), 0.0};
  if (width_px <= 0 || height_px <= 0) return g;
  if (g.height_px < g.width_px / 2.0) {
    g.height_px = g.width_px / 2.0;
  } else if (g.height_px > g.width_px / 2.0) {
    const double grow = 2.0 * g.height_px - g.width_px;
    g.width_px += grow;
    if (edge == ImageEdge::kLeft) g.centre_shift_px = -grow / 2.0;
    if (edge == ImageEdge::kRight) g.centre_shift_px = grow / 2.0;
  }
  return g;
}

double obstruction_corrected_goal_cf(double raw_cf, int width_px, int height_px, ImageEdge edge) {
  if (width_px <= 0 || height_px <= 0) return clamp_cf(raw_cf);
  const GoalBoxGuess g = guess_unobstructed_goal_box(width_px, height_px, edge);
  const double mass_px = clamp_cf(raw_cf) * width_px * height_px / 1000.0;
  return clamp_cf(1000.0 * mass_px / (g.width_px * g.height_px));
}

}  // namespace legged::robot::localisation
