#include "worldsim/physics/leg_ball_contact.h"

#include <algorithm>
#include <cmath>

#include "common/body/body_geometry.h"
#include "common/body/leg_kinematics.h"

namespace legged::worldsim {
namespace {

struct Point3 {
  double f = 0, s = 0, h = 0;
};

Point3 minus(const Point3& a, const Point3& b) { return {a.f - b.f, a.s - b.s, a.h - b.h}; }
double dot(const Point3& a, const Point3& b) { return a.f * b.f + a.s * b.s + a.h * b.h; }
Point3 along(const Point3& a, const Point3& d, double t) { return {a.f + t * d.f, a.s + t * d.s, a.h + t * d.h}; }

}  // namespace

std::array<ForearmMm, 2> front_forearms_mm(const LegJoints& joints) {
  const Paws paws = paws_in_body(joints);
  const GroundContact c = ground_contact(paws, 1.0);
  const double b = std::tan(c.pitch_rad), norm = std::sqrt(1.0 + b * b);
  // The ground line z = a + b x (body axes), through paw 0 at its height.
  const double a = paws[0].z_mm - b * paws[0].x_mm - c.height_mm[0] * norm;
  auto to_ground = [&](const BodyPointMm& p) {
    return Point3{(p.x_mm + b * p.z_mm) / norm, p.y_mm, (p.z_mm - a - b * p.x_mm) / norm};
  };
  body::LegModel upper_only = body::front_leg_model();
  upper_only.lower_mm = 0.0;  // the knee's hinge: the limb without its lower part
  std::array<ForearmMm, 2> out;
  for (int leg : {body::kFrontLeft, body::kFrontRight}) {
    const body::LegAngles angles{joints[3 * leg], joints[3 * leg + 1], joints[3 * leg + 2]};
    const body::LegPointMm k = body::leg_fk(angles, upper_only);
    const body::PlanPointMm j = body::leg_joint_plan_mm(leg);
    const Point3 knee = to_ground({j.x_mm + k.x_mm, j.y_mm + body::side_sign(leg) * k.z_mm, -k.y_mm});
    const Point3 paw = to_ground(paws[leg]);
    out[static_cast<size_t>(leg)] = {knee.f, knee.s, knee.h, paw.f, paw.s, paw.h};
  }
  return out;
}

BallPush push_ball(const LegJoints& joints_before, const LegJoints& joints_after, const Pose2D& body,
                   const Vec2& body_velocity_mps, const Vec2& ball_m, const Vec2& ball_velocity_mps,
                   double ball_radius_m, double frame_s, const LegBallContactDef& def) {
  BallPush out;
  const double r_mm = 1000.0 * ball_radius_m;
  const Vec2 rel = (ball_m - body.position()).rotated(-body.heading_rad) * 1000.0;
  const Point3 centre{rel.x, rel.y, r_mm};
  const Vec2 ball_v = ball_velocity_mps.rotated(-body.heading_rad);
  const Vec2 body_v = body_velocity_mps.rotated(-body.heading_rad);
  Vec2 dv;  // body frame, m/s
  const std::array<ForearmMm, 2> before = front_forearms_mm(joints_before), after = front_forearms_mm(joints_after);
  for (size_t leg = 0; leg < before.size(); ++leg) {
    const ForearmMm& was = before[leg];
    const ForearmMm& now = after[leg];
    const Point3 knee1{now.knee_f, now.knee_s, now.knee_h}, paw1{now.paw_f, now.paw_s, now.paw_h};
    const Point3 knee0{was.knee_f, was.knee_s, was.knee_h}, paw0{was.paw_f, was.paw_s, was.paw_h};
    const Point3 d1 = minus(paw1, knee1);
    const double len2 = dot(d1, d1);
    const double t = len2 > 0.0 ? std::clamp(dot(minus(centre, knee1), d1) / len2, 0.0, 1.0) : 0.0;
    const Point3 p1 = along(knee1, d1, t), p0 = along(knee0, minus(paw0, knee0), t);
    const Point3 gap = minus(centre, p1);
    const double dist = std::sqrt(dot(gap, gap));
    if (!(dist < r_mm + def.forearm_radius_mm) || dist <= 1e-9) continue;
    out.touched = true;
    const Point3 n{gap.f / dist, gap.s / dist, gap.h / dist};
    const double nh = std::hypot(n.f, n.s);
    if (nh <= 1e-9) continue;  // straight down on the top: the carpet takes it all
    const Point3 leg_v{(p1.f - p0.f) / (1000.0 * frame_s) + body_v.x, (p1.s - p0.s) / (1000.0 * frame_s) + body_v.y,
                       (p1.h - p0.h) / (1000.0 * frame_s)};
    const Point3 ball_now{ball_v.x + dv.x, ball_v.y + dv.y, 0.0};
    const double approach = dot(minus(leg_v, ball_now), n);
    if (!(approach > 0.0)) continue;
    const double k = (1.0 + def.restitution) * approach / std::max(nh, def.min_horizontal_normal);
    dv = dv + Vec2{n.f / nh, n.s / nh} * k;
  }
  out.delta_v_mps = dv.rotated(body.heading_rad);
  return out;
}

}  // namespace legged::worldsim
