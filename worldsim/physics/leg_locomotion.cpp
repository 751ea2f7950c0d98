#include "worldsim/physics/leg_locomotion.h"

#include <algorithm>
#include <cmath>

#include "common/body/body_geometry.h"
#include "common/body/leg_kinematics.h"

namespace legged::worldsim {
namespace {

constexpr double kFrameS = 0.008;

}  // namespace

Paws paws_in_body(const LegJoints& joints) {
  static const std::array<body::LegModel, 2> kModels = {body::front_leg_model(), body::rear_leg_model()};
  Paws paws;
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const body::LegAngles a{joints[3 * leg], joints[3 * leg + 1], joints[3 * leg + 2]};
    const body::LegPointMm p = body::leg_fk(a, kModels[body::is_front(leg) ? 0 : 1]);
    const body::PlanPointMm j = body::leg_joint_plan_mm(leg);
    paws[leg] = {j.x_mm + p.x_mm, j.y_mm + body::side_sign(leg) * p.z_mm, -p.y_mm};
  }
  return paws;
}

GroundContact ground_contact(const Paws& paws, double tolerance_mm) {
  // The supports: the front and rear paw whose line (side view, body axes,
  // z = a + b x) has every paw on or above it, the lower hull's edge from
  // the front pair to the rear pair. Comparing body z alone would be wrong
  // on a pitched body: of two paws on the ground the further forward one
  // sits higher in body axes.
  double best_a = 0.0, best_b = 0.0, best_violation = 1e300;
  for (int front : {body::kFrontLeft, body::kFrontRight}) {
    for (int rear : {body::kRearLeft, body::kRearRight}) {
      const double run = paws[front].x_mm - paws[rear].x_mm;
      const double b = std::abs(run) > 1e-6 ? (paws[front].z_mm - paws[rear].z_mm) / run : 0.0;
      const double a = paws[rear].z_mm - b * paws[rear].x_mm;
      double violation = 0.0;  // how far the lowest paw is below the line
      for (const BodyPointMm& p : paws) violation = std::max(violation, a + b * p.x_mm - p.z_mm);
      if (violation < best_violation) {
        best_violation = violation;
        best_a = a;
        best_b = b;
      }
    }
  }
  const double a = best_a, b = best_b;
  const double norm = std::sqrt(1.0 + b * b);
  GroundContact c;
  c.pitch_rad = std::atan(b);
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const BodyPointMm& p = paws[leg];
    c.height_mm[leg] = (p.z_mm - a - b * p.x_mm) / norm;
    c.x_mm[leg] = (p.x_mm + b * p.z_mm) / norm;  // along the ground line
    c.y_mm[leg] = p.y_mm;
    c.on_ground[leg] = c.height_mm[leg] <= tolerance_mm;
  }
  return c;
}

PlanarMotion rigid_motion_keeping(const GroundContact& before, const GroundContact& now,
                                  const std::array<bool, 4>& use) {
  int n = 0;
  double bx = 0, by = 0, nx = 0, ny = 0;
  for (int i = 0; i < 4; ++i) {
    if (!use[i]) continue;
    ++n;
    bx += before.x_mm[i];
    by += before.y_mm[i];
    nx += now.x_mm[i];
    ny += now.y_mm[i];
  }
  PlanarMotion m;
  if (n == 0) return m;
  bx /= n;
  by /= n;
  nx /= n;
  ny /= n;
  double theta = 0.0;
  if (n >= 2) {
    // Kabsch in 2D: the rotation maximising sum (R q_i) . p_i.
    double sxx = 0, sxy = 0;  // sum of dot and cross of (q, p)
    for (int i = 0; i < 4; ++i) {
      if (!use[i]) continue;
      const double qx = now.x_mm[i] - nx, qy = now.y_mm[i] - ny;
      const double px = before.x_mm[i] - bx, py = before.y_mm[i] - by;
      sxx += qx * px + qy * py;
      sxy += qx * py - qy * px;
    }
    theta = std::atan2(sxy, sxx);
  }
  // p = R q + t, with t = centroid_p - R centroid_q: the body's new origin
  // (q = 0) sits at t in the old body frame, turned by theta.
  const double c = std::cos(theta), s = std::sin(theta);
  m.dx_m = (bx - (c * nx - s * ny)) * 1e-3;
  m.dy_m = (by - (s * nx + c * ny)) * 1e-3;
  m.dheading_rad = theta;
  return m;
}

void LegDrive::track(const LegJoints& target) {
  if (!initialised_) {
    for (int j = 0; j < kLegJoints; ++j) joints_[j] = std::isfinite(target[j]) ? target[j] : joints_[j];
    initialised_ = true;
    return;
  }
  const double max_step = def_.joint_max_speed_radps * kFrameS;
  for (int j = 0; j < kLegJoints; ++j) {
    const double want = std::isfinite(target[j]) ? target[j] : joints_[j];
    joints_[j] += std::clamp(want - joints_[j], -max_step, max_step);
  }
}

PlanarMotion LegDrive::frame(const LegJoints& target) {
  if (!initialised_) {
    track(target);
    contact_ = ground_contact(paws_in_body(joints_), def_.ground_tolerance_mm);
    return {};
  }
  track(target);
  const GroundContact now = ground_contact(paws_in_body(joints_), def_.ground_tolerance_mm);
  std::array<bool, 4> use{};
  for (int i = 0; i < 4; ++i) use[i] = contact_.on_ground[i] && now.on_ground[i];
  const PlanarMotion m = rigid_motion_keeping(contact_, now, use);
  contact_ = now;
  return m;
}

}  // namespace legged::worldsim
