#include "robot/motion/pwalk/locus.h"

#include <cmath>

#include "common/core/geometry.h"

namespace legged::robot::pwalk {
namespace {

// t folded into [-PG/2, 3PG/2): the ground stroke is then one interval.
double fold(int pg, double t) {
  const double period = 2.0 * pg;
  double u = std::fmod(t + 0.5 * pg, period);
  if (u < 0.0) u += period;
  return u - 0.5 * pg;
}

body::GroundPointMm lerp(const body::GroundPointMm& a, const body::GroundPointMm& b, double w) {
  return {a.f_mm + (b.f_mm - a.f_mm) * w, a.s_mm + (b.s_mm - a.s_mm) * w, a.h_mm + (b.h_mm - a.h_mm) * w};
}

}  // namespace

PawLocus make_paw_locus(int leg, const StepMotion& motion, double home_f_mm, double home_s_mm, double lift_mm) {
  const body::PlanPointMm j = body::leg_joint_plan_mm(leg);
  const double d_forward = motion.forward_mm - motion.turn_ccw_rad * j.y_mm;
  const double d_left = motion.left_mm + motion.turn_ccw_rad * j.x_mm;
  const double d_out = body::side_sign(leg) * d_left;  // sideways, out of this leg's side
  PawLocus locus;
  locus.touchdown = {home_f_mm + 0.5 * d_forward, home_s_mm + 0.5 * d_out, 0.0};
  locus.liftoff = {home_f_mm - 0.5 * d_forward, home_s_mm - 0.5 * d_out, 0.0};
  locus.lift_mm = lift_mm;
  return locus;
}

LocusEdge locus_edge(int pg, double t_frames) {
  const double t = fold(pg, t_frames);
  const double half = 0.5 * pg;
  if (t <= half) return LocusEdge::kGround;
  if (t < half + frames_up(pg)) return LocusEdge::kUp;
  if (t <= half + frames_up(pg) + frames_back(pg)) return LocusEdge::kBack;
  return LocusEdge::kDown;
}

body::GroundPointMm locus_point(const PawLocus& locus, int pg, double t_frames) {
  const double t = fold(pg, t_frames);
  const double half = 0.5 * pg;
  const double up = frames_up(pg), back = frames_back(pg);
  if (t <= half) {
    // Ground: touchdown at -PG/2, home at 0, liftoff at +PG/2.
    return lerp(locus.touchdown, locus.liftoff, (t + half) / pg);
  }
  body::GroundPointMm top_liftoff = locus.liftoff, top_touchdown = locus.touchdown;
  top_liftoff.h_mm = top_touchdown.h_mm = locus.lift_mm;
  double e = t - half;
  if (e < up) return lerp(locus.liftoff, top_liftoff, e / up);
  e -= up;
  if (e <= back) return lerp(top_liftoff, top_touchdown, e / back);
  e -= back;
  return lerp(top_touchdown, locus.touchdown, e / up);
}

double canter_offset_mm(int pg, double t_frames) { return kCanterAmplitudeMm * std::sin(2.0 * kPi * t_frames / pg); }

}  // namespace legged::robot::pwalk
