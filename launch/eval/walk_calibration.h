// Fitting PWalk's odometry calibration equations (seed 6.5: odometry is
// "scaled using calibration equations") from walk trials in simulation.
//
// REQUIRES: a WalkEvalSetup (the world's leg model; its robot model's own
//           calibration is ignored while fitting) and a walk type (0 or 1)
//           with its stance (the appendix table's, or a walk profile's).
// PROVIDES: fit_line(): least-squares y = gain x + offset;
//           fit_calibration(): per axis, a sweep of commanded steps (forward
//           -10..10 cm, left -4..4 cm, turn -T..T deg with T = 30 fast trot,
//           40 trot; five points each, the on-the-spot trial shared), each a
//           walk-eval trial measuring the achieved step from ground truth,
//           and the line through achieved against commanded: the
//           OdometryCalibration that makes PWalk's odometry match the truth.
// Pure and deterministic (the trials are; see walk_eval.h).
#pragma once

#include <vector>

#include "common/config/robot_model.h"
#include "launch/eval/walk_eval.h"

namespace legged::eval {

struct LineFit {
  double gain = 1.0;
  double offset = 0.0;
};

// Least squares over (x[i], y[i]); needs two distinct x values, otherwise
// gain 1, offset 0.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

struct CalibrationPoint {
  char axis = 'f';            // 'f' forward (cm), 'l' left (cm), 't' turn (deg)
  double commanded = 0.0;     // per step
  double achieved = 0.0;      // per step, ground truth
};

struct CalibrationFit {
  WalkType walk_type = WalkType::kFastTrot;
  OdometryCalibration calibration;
  std::vector<CalibrationPoint> points;
  std::string error;  // a trial's WalkTrialResult::error: the fit is not valid
};

// `stance` gives walk_type, PG and stance; its motion fields are ignored.
CalibrationFit fit_calibration(const WalkEvalSetup& setup, const robot::pwalk::ParaWalkParams& stance);

}  // namespace legged::eval
