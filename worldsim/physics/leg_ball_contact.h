// The ball against a robot's front forearms: the kick (seed section 6.4:
// both fore-limbs brought down in parallel on a ball held against the
// chest) and every other touch of a front leg, as a contact of the legs the
// motors actually reached.
//
// REQUIRES: the 12 leg joints the motors reached at the start and at the
//           end of one 8 ms frame (LegDrive::joints()), the body's plan
//           pose and velocity, the ball's position and velocity, and a
//           LegBallContactDef.
// PROVIDES: push_ball(): the change of the ball's plan velocity that frame.
//
// MODEL. Each front forearm is a capsule of forearm_radius_mm around the
// segment from its knee to its paw (leg_fk() of common/body/leg_kinematics.h
// with and without the lower limb), placed on the body like the paws
// (paws_in_body(), leg_locomotion.h) and put in the ground frame of the
// frame's end: the ground line through the supporting paws
// (ground_contact()) fixes the body's pitch and height, so each point has
// a distance along the ground, a side offset and a height. The ball is a
// sphere resting on the carpet (its centre radius_m up). Where the
// forearm's capsule at the frame's end overlaps the ball, the contact
// normal n runs from the nearest point of the segment to the ball's centre;
// that point's velocity is its motion over the frame (the same segment
// parameter at the start and the end, the body's own velocity added). If
// the leg approaches the ball along n faster than the ball moves away, the
// ball gets the impulse of a collision with an unyielding leg (restitution
// e): its normal velocity becomes the leg's plus e times the approach. The
// carpet takes the vertical part, so the impulse acts along n's horizontal
// part n_h, Delta v = (1 + e) v_n n_h / |n_h|^2: a leg pressing down on the
// ball's upper back squeezes it forward between leg and carpet (the seed's
// "scissors lever"). |n_h| is taken as at least min_horizontal_normal, so a
// leg pressing on the very top cannot squeeze it out without bound.
// Pure, deterministic, no allocation; the world applies the result.
#pragma once

#include <array>

#include "common/core/geometry.h"
#include "worldsim/physics/leg_locomotion.h"

namespace legged::worldsim {

struct LegBallContactDef {
  double forearm_radius_mm = 14.0;     // the ERS-110's forearm, paw included
  double restitution = 0.5;            // leg against ball
  double min_horizontal_normal = 0.3;  // floor of |n_h| in the squeeze
};

struct BallPush {
  bool touched = false;  // a forearm overlapped the ball at the frame's end
  Vec2 delta_v_mps;      // field frame; zero when no forearm pushed
};

// The body's plan pose is where its origin stands on the ground (field
// frame, metres, heading counter-clockwise); velocities in m/s.
BallPush push_ball(const LegJoints& joints_before, const LegJoints& joints_after, const Pose2D& body,
                   const Vec2& body_velocity_mps, const Vec2& ball_m, const Vec2& ball_velocity_mps,
                   double ball_radius_m, double frame_s, const LegBallContactDef& def);

// The front forearms' knees and paws in the ground frame of `joints` (f
// along the ground from below the body origin, s to the left, h up; mm),
// front left first.
struct ForearmMm {
  double knee_f = 0, knee_s = 0, knee_h = 0;
  double paw_f = 0, paw_s = 0, paw_h = 0;
};
std::array<ForearmMm, 2> front_forearms_mm(const LegJoints& joints);

}  // namespace legged::worldsim
