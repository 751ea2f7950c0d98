#include "robot/behaviour/skills/track_ball.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::skills {

HeadTarget head_angles_for(const Vec2& ball_body_m, double ball_radius_m, const HeadDef& head) {
  // Steps 1-4: ball centre relative to the neck joint, body frame.
  double bx = ball_body_m.x - head.neck_forward_m;
  const double by = ball_body_m.y;
  const double bz = ball_radius_m - head.neck_height_m;
  // Step 5: the ball must be at least the neck length in front.
  bx = std::max(bx, kMinAheadM);
  HeadTarget t;
  t.head_type = HeadType::kAbsolute;
  // Step 6: tilt in the vertical plane through B.
  t.tilt_rad = std::clamp(std::atan2(bz, std::hypot(bx, by)), head.tilt_min_rad, head.tilt_max_rad);
  // Steps 7-8: pan in the horizontal plane.
  t.pan_rad = std::clamp(std::atan2(by, bx), head.pan_min_rad, head.pan_max_rad);
  return t;
}

HeadTarget track_ball(const Vec2& ball_body_m, double ball_radius_m, const HeadDef& head,
                      double tilt_reading_rad, double pan_reading_rad) {
  const HeadTarget aim = head_angles_for(ball_body_m, ball_radius_m, head);
  const double dtilt = aim.tilt_rad - tilt_reading_rad;
  const double dpan = aim.pan_rad - pan_reading_rad;
  HeadTarget out;
  if (std::max(std::abs(dtilt), std::abs(dpan)) > kAggressiveRad) {
    out.head_type = HeadType::kAbsolute;
    out.tilt_rad = std::clamp(tilt_reading_rad + kAggressiveGain * dtilt, head.tilt_min_rad, head.tilt_max_rad);
    out.pan_rad = std::clamp(pan_reading_rad + kAggressiveGain * dpan, head.pan_min_rad, head.pan_max_rad);
  } else {
    out.head_type = HeadType::kRelative;
    out.tilt_rad = kSmoothGain * dtilt;
    out.pan_rad = kSmoothGain * dpan;
  }
  return out;
}

}  // namespace legged::robot::skills
