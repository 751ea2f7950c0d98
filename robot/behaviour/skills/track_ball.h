// TrackBall (seed 7.5): the head only, keeping the ball in the centre of
// the image; always run beside a skill that drives the legs.
//
// REQUIRES: the ball's position relative to the body (body frame, ground
//           projection; its centre is ball_radius_m above the carpet), the
//           head's pan/tilt joint readings and the last head target, the
//           HeadDef (neck position, snout length, limits).
// PROVIDES: a HeadTarget: head_type absolute or relative and the
//           tilt/pan for the WalkCommand.
// The formula (seed's 8 steps; our percepts are already in the body frame,
// so steps 1-4 reduce to taking the ball centre relative to the neck joint,
// the camera being on the head's axis snout_length_m from the neck):
//   1-4. B = ball centre - neck joint (body frame, the head's pan/tilt
//        already undone by perception);
//   5.   clip: B.x at least kMinAheadM (4 cm, the seed's neck length) so
//        a ball under the chin still gives a reachable target;
//   6.   tilt = atan2(B.z, |B.xy|) (the camera on the head axis looks
//        through the neck joint's line to B);
//   7-8. pan = atan2(B.y, B.x); both clipped to the head's range.
// The correction is target - reading. When the ball is far from the
// image centre (the larger of |dpan|, |dtilt| above kAggressiveRad) the head
// goes there absolutely at kAggressiveGain (within the seed's 80-120 %);
// near the centre it moves relatively by kSmoothGain (within 20-40 %) of
// the correction from the last target: slow and steady. Pure.
#pragma once

#include "common/config/robot_model.h"
#include "common/core/geometry.h"
#include "robot/core/walk_command.h"

namespace legged::robot::skills {

constexpr double kMinAheadM = 0.04;
constexpr double kAggressiveRad = 0.20;  // ~11 degrees, a fifth of the horizontal view
constexpr double kAggressiveGain = 1.0;
constexpr double kSmoothGain = 0.3;

struct HeadTarget {
  HeadType head_type = HeadType::kAbsolute;
  double tilt_rad = 0.0;
  double pan_rad = 0.0;
};

// Where the head must point (absolute, clipped) to centre a ball at
// ball_body_m: steps 1-8 above.
HeadTarget head_angles_for(const Vec2& ball_body_m, double ball_radius_m, const HeadDef& head);

HeadTarget track_ball(const Vec2& ball_body_m, double ball_radius_m, const HeadDef& head,
                      double tilt_reading_rad, double pan_reading_rad);

}  // namespace legged::robot::skills
