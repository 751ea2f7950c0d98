#include "common/body/leg_kinematics.h"

#include <algorithm>
#include <cmath>

namespace legged::body {
namespace {

// Rounding slack: a target this close to the workspace boundary is treated
// as on it rather than reported as clamped.
constexpr double kSlack = 1e-9;

// The paw's squared distance from the joint as a function of the knee:
//   r^2(A3) = C + 2 R cos(A3 - phi),
// from |hinge|^2 + |hinge->paw|^2 + 2 hinge.(hinge->paw) with the hinge at
// (u, v) = (l3, l1) and the paw l2 along the lower limb (GEOMETRY.md).
struct ReachCurve {
  double c;
  double r;
  double phi;
};

ReachCurve reach_curve(const LegModel& leg) {
  const double l1 = leg.upper_mm, l2 = leg.lower_mm, l3 = leg.knee_offset_mm;
  const double a = l1 * l2 - l3 * l3;
  const double b = l3 * (l1 + l2);
  return {l1 * l1 + l2 * l2 + 2.0 * l3 * l3, std::hypot(a, b), std::atan2(b, a)};
}

void limb_plane(const LegModel& leg, double a3, double* u, double* v) {
  const double s = std::sin(a3), c = std::cos(a3);
  // 2 l3 sin^2(A3/2) = l3 (1 - cos A3); 2 l3 sin(A3/2) cos(A3/2) = l3 sin A3.
  *u = leg.knee_offset_mm * (1.0 - c) + leg.lower_mm * s;
  *v = leg.upper_mm + leg.knee_offset_mm * s + leg.lower_mm * c;
}

double clamp_flag(double value, double lo, double hi, bool* clamped) {
  if (value < lo) {
    if (value < lo - kSlack) *clamped = true;
    return lo;
  }
  if (value > hi) {
    if (value > hi + kSlack) *clamped = true;
    return hi;
  }
  return value;
}

}  // namespace

LegModel front_leg_model() { return LegModel{}; }

LegModel rear_leg_model() {
  LegModel leg;
  leg.lower_mm = 76.0;
  leg.knee_bends_paw_forward = false;
  return leg;
}

double straight_knee_rad(const LegModel& leg) { return std::max(reach_curve(leg).phi, leg.limits.a3_min_rad); }

double max_reach_mm(const LegModel& leg) {
  const ReachCurve rc = reach_curve(leg);
  return std::sqrt(rc.c + 2.0 * rc.r * std::cos(straight_knee_rad(leg) - rc.phi));
}

double min_reach_mm(const LegModel& leg) {
  const ReachCurve rc = reach_curve(leg);
  return std::sqrt(rc.c + 2.0 * rc.r * std::cos(leg.limits.a3_max_rad - rc.phi));
}

LegPointMm leg_fk(const LegAngles& angles, const LegModel& leg) {
  double u, v;
  limb_plane(leg, angles.a3_rad, &u, &v);
  // A rear leg's equations run in the fore-aft mirrored frame (header).
  const double a2 = leg.knee_bends_paw_forward ? angles.a2_rad : -angles.a2_rad;
  const double w = v * std::cos(angles.a1_rad);  // the limb plane's v seen in the x-y plane
  const double s2 = std::sin(a2), c2 = std::cos(a2);
  const double x = u * c2 + w * s2;
  LegPointMm p;
  p.x_mm = leg.knee_bends_paw_forward ? x : -x;
  p.y_mm = -u * s2 + w * c2;
  p.z_mm = v * std::sin(angles.a1_rad);
  return p;
}

LegIkResult leg_ik(const LegPointMm& target, const LegModel& leg) {
  const JointLimits& lim = leg.limits;
  const ReachCurve rc = reach_curve(leg);
  const double a3_lo = std::max(rc.phi, lim.a3_min_rad);  // straight_knee_rad()
  LegIkResult out;
  if (!std::isfinite(target.x_mm) || !std::isfinite(target.y_mm) || !std::isfinite(target.z_mm)) {
    out.angles = {0.0, 0.0, a3_lo};
    out.clamped = true;
    return out;
  }
  double x = leg.knee_bends_paw_forward ? target.x_mm : -target.x_mm;
  double y = target.y_mm, z = target.z_mm;

  // A3 from the distance alone, on the branch A3 >= A3_straight.
  const double r2 = x * x + y * y + z * z;
  const double k_hi = a3_lo == rc.phi ? 1.0 : std::cos(a3_lo - rc.phi);
  const double k_lo = std::cos(lim.a3_max_rad - rc.phi);
  const double k_raw = (r2 - rc.c) / (2.0 * rc.r);
  bool radius_clamped = false;
  const double k = clamp_flag(k_raw, k_lo, k_hi, &radius_clamped);
  const double a3 = rc.phi + std::acos(std::min(1.0, k));
  if (radius_clamped) {
    // Move the target along its ray onto the reachable shell.
    const double r_new = std::sqrt(rc.c + 2.0 * rc.r * k);
    const double r = std::sqrt(r2);
    if (r > kSlack) {
      x *= r_new / r;
      y *= r_new / r;
      z *= r_new / r;
    } else {
      x = 0.0;
      y = r_new;
      z = 0.0;
    }
    out.clamped = true;
  }
  double u, v;
  limb_plane(leg, a3, &u, &v);
  v = std::max(v, kSlack);  // v > 0 on the IK box for the ERS-110 sizes; guard others

  // A1 = asin(z / v): the upper limb (along v) is what leaves the body side.
  bool angle_clamped = false;
  const double a1_raw = std::asin(clamp_flag(z / v, -1.0, 1.0, &angle_clamped));
  const double a1 = clamp_flag(a1_raw, lim.a1_min_rad, lim.a1_max_rad, &angle_clamped);

  // A2: cos A2 = (y w + u x) / (u^2 + w^2), sin A2 = (x w - u y) / (u^2 + w^2)
  // with w = v cos A1; atan2 gives the appendix's +-acos with its sign.
  const double w = v * std::cos(a1);
  const double a2_mirror = std::atan2(x * w - u * y, y * w + u * x);
  const double a2_raw = leg.knee_bends_paw_forward ? a2_mirror : -a2_mirror;
  const double a2 = clamp_flag(a2_raw, lim.a2_min_rad, lim.a2_max_rad, &angle_clamped);

  out.angles = {a1, a2, a3};
  out.clamped = out.clamped || angle_clamped;
  return out;
}

}  // namespace legged::body
