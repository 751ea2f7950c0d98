#include "robot/behaviour/skills/scan_for_ball.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::skills {

ScanRect default_scan_rect(const HeadDef& head) {
  ScanRect r;
  r.pan_left_rad = 0.85 * head.pan_max_rad;
  r.pan_right_rad = 0.85 * head.pan_min_rad;
  r.tilt_upper_rad = std::min(-0.05, head.tilt_max_rad);
  r.tilt_lower_rad = std::max(-0.75, head.tilt_min_rad);
  return r;
}

void ScanForBall::start(bool clockwise, const ScanRect& rect) {
  rect_ = rect;
  clockwise_ = clockwise;
  s_ = 0.0;
  laps_ = 0;
}

double ScanForBall::perimeter() const {
  const double w = std::abs(rect_.pan_left_rad - rect_.pan_right_rad);
  const double h = std::abs(rect_.tilt_upper_rad - rect_.tilt_lower_rad);
  return 2.0 * (w + h);
}

HeadTarget ScanForBall::at(double s) const {
  const double w = std::abs(rect_.pan_left_rad - rect_.pan_right_rad);
  const double h = std::abs(rect_.tilt_upper_rad - rect_.tilt_lower_rad);
  // Corners in the order visited, clockwise from the upper left (the robot's
  // view): upper-left, upper-right, lower-right, lower-left. Anticlockwise
  // visits them mirrored: upper-right, upper-left, lower-left, lower-right.
  const double left = clockwise_ ? rect_.pan_left_rad : rect_.pan_right_rad;
  const double right = clockwise_ ? rect_.pan_right_rad : rect_.pan_left_rad;
  const double up = rect_.tilt_upper_rad, low = rect_.tilt_lower_rad;
  HeadTarget t;
  t.head_type = HeadType::kAbsolute;
  auto lerp = [](double a, double b, double f) { return a + (b - a) * f; };
  if (s < w) {
    t.pan_rad = lerp(left, right, s / w);
    t.tilt_rad = up;
  } else if (s < w + h) {
    t.pan_rad = right;
    t.tilt_rad = lerp(up, low, (s - w) / h);
  } else if (s < 2 * w + h) {
    t.pan_rad = lerp(right, left, (s - w - h) / w);
    t.tilt_rad = low;
  } else {
    t.pan_rad = left;
    t.tilt_rad = lerp(low, up, (s - 2 * w - h) / h);
  }
  return t;
}

HeadTarget ScanForBall::step() {
  const HeadTarget t = at(s_);
  s_ += rect_.speed_rad_per_tick;
  const double p = perimeter();
  if (p <= 0.0) return t;
  while (s_ >= p) {
    s_ -= p;
    ++laps_;
  }
  return t;
}

}  // namespace legged::robot::skills
