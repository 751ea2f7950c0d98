// Least-squares fit of the seed's robot distance curve (report 4.3.2,
// "A, B and C were manually adjusted"; here fitted):
//   visualDist = A * [ln(B / avgPixels)]^C.
//
// REQUIRES: samples of (avgPixels, true distance > 0); at least 3.
// PROVIDES: fit_distance_curve(): the A, B, C minimising the sum of squared
//   RELATIVE errors sum(((visualDist_i - d_i) / d_i)^2), so near and far
//   samples weigh alike (the metric the evaluation reports). For fixed B and
//   C the best A is closed-form (the problem is linear in A); B and C are
//   found by a grid over ln(B) and C, refined around the best cell (the
//   seed's own tuner searched "coarsely, then more finely around the best
//   parameter set"). B ranges over (max avgPixels, 1000 x max avgPixels] so
//   every sample's log is positive; C over [0.1, 4]. Deterministic.
//   Also the fit's RMS and median relative error over the samples.
#pragma once

#include <vector>

#include "common/core/status.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::tools {

struct DistanceSample {
  double avg_pixels = 0.0;
  double distance_m = 0.0;
};

struct CurveFitResult {
  robot::RobotDistanceFit fit;
  double rms_relative_error = 0.0;
  double median_relative_error = 0.0;
  int samples = 0;
};

Expected<CurveFitResult> fit_distance_curve(const std::vector<DistanceSample>& samples);

}  // namespace legged::tools
