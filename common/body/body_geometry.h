// Body geometry and the ground-to-leg transform (seed appendix "Co-ordinate
// Transformation for Robot front and back height", "Projection on Ground
// Plane"; derivation in common/body/GEOMETRY.md).
//
// BODY (DESIGN section 8): 240 mm long, 120 mm wide. The legs join the body
// sides (|lateral| = 60 mm) at 65 mm ahead of (shoulders) and behind (hips)
// the body centre, so shoulder and hip are 130 mm apart along the body and
// all four lie on a circle of radius hypot(65, 60) = 88.5 mm about the
// centre, the circle the seed's turn is tangent to.
//
// GROUND FRAME (per leg, mm): origin on the ground vertically below the
// leg's joint ("shoulder ground" / "hip ground"); f forward (horizontal, in
// the body's heading), s sideways out of the body, h up from the ground.
//
// PITCH: the shoulder stands hF and the hip hB above the ground, so the body
// pitches nose-down by theta = asin((hB - hF) / 130 mm). The leg frame (x
// along the body top, y down through the body) is the ground frame turned
// by theta about the sideways axis:
//   x = f cos(theta) + (H - h) sin(theta)
//   y = (H - h) cos(theta) - f sin(theta)
//   z = s
// with H = hF for a front leg and hB for a rear leg. Pure.
#pragma once

#include "common/body/leg_kinematics.h"

namespace legged::body {

constexpr double kLegForwardMm = 65.0;  // shoulders ahead of, hips behind the centre
constexpr double kLegLateralMm = 60.0;  // joints on the body sides
constexpr double kShoulderToHipMm = 2.0 * kLegForwardMm;

struct GroundPointMm {
  double f_mm = 0.0;
  double s_mm = 0.0;
  double h_mm = 0.0;
};

// Body-frame plan position of a leg's joint: +x forward, +y left of the body
// centre (DESIGN section 5 robot frame), in mm.
struct PlanPointMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
};
PlanPointMm leg_joint_plan_mm(int leg);

// +1 for a left leg (s out = body +y), -1 for a right leg.
inline double side_sign(int leg) { return is_left(leg) ? 1.0 : -1.0; }

// Nose-down pitch from the two heights; |hB - hF| beyond 130 mm is clamped to
// a vertical body rather than producing NaN (validate() keeps it far away).
double body_pitch_rad(double hf_mm, double hb_mm);

// A paw's ground point to the leg frame, for a leg whose joint stands
// joint_height_mm above the ground on a body pitched by pitch_rad.
LegPointMm ground_to_leg(const GroundPointMm& g, double joint_height_mm, double pitch_rad);

// The inverse: where a leg-frame point is relative to the joint's ground
// point (h = height above the ground).
GroundPointMm leg_to_ground(const LegPointMm& p, double joint_height_mm, double pitch_rad);

}  // namespace legged::body
