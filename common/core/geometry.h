// Planar geometry in SI units: metres and radians.
//
// Pose2D is a position and a heading counter-clockwise from +x. Angles are
// kept in (-pi, pi] by normalize_angle_rad. Relative coordinates ("robot
// frame") have +x forward and +y to the left of the body.
#pragma once

#include <cmath>

namespace legged {

constexpr double kPi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps any finite angle into (-pi, pi].
inline double normalize_angle_rad(double a) {
  a = std::fmod(a, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  double dot(const Vec2& o) const { return x * o.x + y * o.y; }
  double cross(const Vec2& o) const { return x * o.y - y * o.x; }
  double norm() const { return std::hypot(x, y); }
  double angle_rad() const { return std::atan2(y, x); }
  Vec2 rotated(double a_rad) const {
    const double c = std::cos(a_rad), s = std::sin(a_rad);
    return {c * x - s * y, s * x + c * y};
  }
  static Vec2 from_polar(double r, double a_rad) {
    return {r * std::cos(a_rad), r * std::sin(a_rad)};
  }
};

struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
  // A point given relative to this pose (robot frame) in the parent frame.
  Vec2 to_parent(const Vec2& rel) const { return position() + rel.rotated(heading_rad); }
  // A point of the parent frame expressed relative to this pose.
  Vec2 to_relative(const Vec2& p) const { return (p - position()).rotated(-heading_rad); }
  // Moves the pose by a displacement given in its own frame (odometry).
  Pose2D moved_by(double dx_m, double dy_m, double dheading_rad) const {
    const Vec2 p = to_parent({dx_m, dy_m});
    return {p.x, p.y, normalize_angle_rad(heading_rad + dheading_rad)};
  }
};

// Distance from point p to the segment a-b.
inline double distance_point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (p - (a + ab * t)).norm();
}

}  // namespace legged
