#include "common/body/body_geometry.h"

#include <algorithm>
#include <cmath>

namespace legged::body {

PlanPointMm leg_joint_plan_mm(int leg) {
  return {is_front(leg) ? kLegForwardMm : -kLegForwardMm, side_sign(leg) * kLegLateralMm};
}

double body_pitch_rad(double hf_mm, double hb_mm) {
  return std::asin(std::clamp((hb_mm - hf_mm) / kShoulderToHipMm, -1.0, 1.0));
}

LegPointMm ground_to_leg(const GroundPointMm& g, double joint_height_mm, double pitch_rad) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  const double below = joint_height_mm - g.h_mm;  // paw this far below the joint
  return {g.f_mm * c + below * s, below * c - g.f_mm * s, g.s_mm};
}

GroundPointMm leg_to_ground(const LegPointMm& p, double joint_height_mm, double pitch_rad) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  const double below = p.x_mm * s + p.y_mm * c;
  return {p.x_mm * c - p.y_mm * s, p.z_mm, joint_height_mm - below};
}

}  // namespace legged::body
