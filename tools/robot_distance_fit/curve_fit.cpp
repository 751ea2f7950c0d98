#include "tools/robot_distance_fit/curve_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/core/statistics.h"

namespace legged::tools {

namespace {

constexpr double kMinC = 0.1, kMaxC = 4.0;
constexpr double kMaxBOverAvg = 1000.0;
constexpr int kGrid = 41;
constexpr int kRefinements = 6;

struct Candidate {
  double log_b = 0.0, c = 1.0, a = 0.0, cost = std::numeric_limits<double>::infinity();
};

// The best A and its cost for given ln(B) and C.
Candidate evaluate(const std::vector<DistanceSample>& s, double log_b, double c) {
  double num = 0.0, den = 0.0;
  for (const DistanceSample& x : s) {
    const double f = std::pow(log_b - std::log(x.avg_pixels), c) / x.distance_m;
    num += f;
    den += f * f;
  }
  Candidate out{log_b, c, 0.0, std::numeric_limits<double>::infinity()};
  if (!(den > 0.0) || !std::isfinite(den)) return out;
  out.a = num / den;
  double cost = 0.0;
  for (const DistanceSample& x : s) {
    const double r = out.a * std::pow(log_b - std::log(x.avg_pixels), c) / x.distance_m - 1.0;
    cost += r * r;
  }
  out.cost = cost;
  return out;
}

}  // namespace

Expected<CurveFitResult> fit_distance_curve(const std::vector<DistanceSample>& samples) {
  if (samples.size() < 3) return Status::Error("robot distance fit: fewer than 3 samples");
  double max_avg = 0.0;
  for (const DistanceSample& s : samples) {
    if (!(s.avg_pixels > 0.0) || !(s.distance_m > 0.0) || !std::isfinite(s.avg_pixels) ||
        !std::isfinite(s.distance_m)) {
      return Status::Error("robot distance fit: a sample with avg_pixels or distance not positive");
    }
    max_avg = std::max(max_avg, s.avg_pixels);
  }
  // ln(B) strictly above ln(max avg): every sample's log positive.
  double lo_b = std::log(max_avg) + 1e-3, hi_b = std::log(max_avg * kMaxBOverAvg);
  double lo_c = kMinC, hi_c = kMaxC;
  Candidate best;
  for (int round = 0; round <= kRefinements; ++round) {
    const double step_b = (hi_b - lo_b) / (kGrid - 1), step_c = (hi_c - lo_c) / (kGrid - 1);
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const Candidate c = evaluate(samples, lo_b + i * step_b, lo_c + j * step_c);
        if (c.cost < best.cost) best = c;
      }
    }
    // Refine: two cells either side of the best, within the allowed box.
    lo_b = std::max(std::log(max_avg) + 1e-3, best.log_b - 2 * step_b);
    hi_b = best.log_b + 2 * step_b;
    lo_c = std::max(kMinC, best.c - 2 * step_c);
    hi_c = std::min(kMaxC, best.c + 2 * step_c);
  }
  if (!std::isfinite(best.cost)) return Status::Error("robot distance fit: no finite fit");

  CurveFitResult out;
  out.fit = {best.a, std::exp(best.log_b), best.c};
  out.samples = static_cast<int>(samples.size());
  std::vector<double> rel;
  for (const DistanceSample& s : samples) {
    rel.push_back(std::abs(robot::visual_distance_m(out.fit, s.avg_pixels) - s.distance_m) / s.distance_m);
  }
  double sq = 0.0;
  for (double r : rel) sq += r * r;
  out.rms_relative_error = std::sqrt(sq / rel.size());
  out.median_relative_error = median(rel).value_or(0.0);
  return out;
}

}  // namespace legged::tools
