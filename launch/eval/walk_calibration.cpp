#include "launch/eval/walk_calibration.h"

#include <cmath>

#include "robot/motion/pwalk/pwalk.h"

namespace legged::eval {

namespace pw = legged::robot::pwalk;

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 2) return {};
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 1e-12) return {};
  const double gain = sxy / sxx;
  return {gain, my - gain * mx};
}

CalibrationFit fit_calibration(const WalkEvalSetup& setup, const pw::ParaWalkParams& stance) {
  WalkEvalSetup s = setup;
  s.robot.odometry_calibration = {};  // measure against the uncalibrated walk
  const double step_s = stance.pg * pw::kFrameS;
  const double turn_max = stance.walk_type == WalkType::kFastTrot ? 30.0 : 40.0;
  CalibrationFit fit;
  fit.walk_type = stance.walk_type;

  auto run = [&](double fwd, double left, double turn) {
    WalkTrialSpec t;
    t.name = "calibration";
    t.params = stance;
    t.params.forward_cm = fwd;
    t.params.left_cm = left;
    t.params.turn_ccw_deg = turn;
    // Room to walk: forward and back from the centre line's ends, sideways
    // from the middle, turns in the centre circle.
    t.start = {fwd > 0 ? -1.1 : (fwd < 0 ? 1.1 : 0.0), left > 0 ? -0.5 : (left < 0 ? 0.5 : 0.0), 0.0};
    WalkTrialResult r = run_walk_trial(s, t);
    if (!r.error.empty() && fit.error.empty()) fit.error = r.error;
    return r;
  };
  const WalkTrialResult spot = run(0, 0, 0);
  std::vector<double> fx, fy, lx, ly, tx, ty;
  auto add = [&](char axis, double commanded, double achieved, std::vector<double>* xs, std::vector<double>* ys) {
    xs->push_back(commanded);
    ys->push_back(achieved);
    fit.points.push_back({axis, commanded, achieved});
  };
  const double step_min = step_s / 60.0;
  add('f', 0, spot.forward_cm_per_min * step_min, &fx, &fy);
  add('l', 0, spot.left_cm_per_min * step_min, &lx, &ly);
  add('t', 0, spot.turn_deg_per_s * step_s, &tx, &ty);
  for (double k : {-1.0, -0.5, 0.5, 1.0}) {
    add('f', 10.0 * k, run(10.0 * k, 0, 0).forward_cm_per_min * step_min, &fx, &fy);
    add('l', 4.0 * k, run(0, 4.0 * k, 0).left_cm_per_min * step_min, &lx, &ly);
    add('t', turn_max * k, run(0, 0, turn_max * k).turn_deg_per_s * step_s, &tx, &ty);
  }
  const LineFit f = fit_line(fx, fy), l = fit_line(lx, ly), t = fit_line(tx, ty);
  fit.calibration = {f.gain, f.offset, l.gain, l.offset, t.gain, t.offset};
  return fit;
}

}  // namespace legged::eval
