// ScanForBall (seed 7.6): the head only, driven around a rectangle of pan
// and tilt, one upper and one lower scan per lap.
//
// REQUIRES: start() with the direction (the strategy's choice: clockwise,
//           as the robot sees it, when the target goal is on its left, so
//           a ball hit by the head in the lower scan rolls toward the
//           target) and the rectangle (ScanRect: pan from left to right,
//           tilt from upper to lower, speed); then one step() per tick.
// PROVIDES: step(): an absolute HeadTarget on the rectangle's perimeter,
//           advancing speed_rad_per_tick along it each tick; laps() counts
//           finished laps. Clockwise runs the upper edge left to right, down
//           the right side, the lower edge right to left (the leftward lower
//           scan), up the left side. Pure state; deterministic.
#pragma once

#include "common/config/robot_model.h"
#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::skills {

struct ScanRect {
  double pan_left_rad = 1.4;
  double pan_right_rad = -1.4;
  double tilt_upper_rad = -0.05;
  double tilt_lower_rad = -0.75;
  double speed_rad_per_tick = 0.16;  // along the perimeter
};

// The default rectangle inside the head's limits.
ScanRect default_scan_rect(const HeadDef& head);

class ScanForBall {
 public:
  void start(bool clockwise, const ScanRect& rect);
  HeadTarget step();
  int laps() const { return laps_; }
  bool clockwise() const { return clockwise_; }

 private:
  HeadTarget at(double s) const;
  double perimeter() const;

  ScanRect rect_;
  bool clockwise_ = true;
  double s_ = 0.0;  // distance travelled along the current lap
  int laps_ = 0;
};

}  // namespace legged::robot::skills
