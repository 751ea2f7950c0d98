// The robot distance curve fit (tools/robot_distance_fit/curve_fit.h):
// it recovers a known curve from exact samples, fits noisy ones with a
// small error, and refuses degenerate input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/core/rng.h"
#include "tools/robot_distance_fit/curve_fit.h"

namespace legged::tools {
namespace {

std::vector<DistanceSample> samples_of(const robot::RobotDistanceFit& truth, double noise, uint64_t seed) {
  std::vector<DistanceSample> out;
  RngStream rng(seed, 1);
  for (int i = 0; i < 200; ++i) {
    const double avg = std::exp(rng.uniform(std::log(20.0), std::log(900.0)));
    const double d = robot::visual_distance_m(truth, avg) * (1.0 + noise * rng.normal());
    out.push_back({avg, d});
  }
  return out;
}

TEST(RobotDistanceFit, RecoversTheCurveFromExactSamples) {
  const robot::RobotDistanceFit truth{0.03, 9000.0, 1.8};
  const auto fit = fit_distance_curve(samples_of(truth, 0.0, 3));
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_LT(fit->rms_relative_error, 0.01);
  // The curve, not necessarily each constant (A, B, C trade off), matches.
  for (double avg : {25.0, 100.0, 400.0, 850.0}) {
    const double want = robot::visual_distance_m(truth, avg);
    EXPECT_NEAR(robot::visual_distance_m(fit->fit, avg), want, 0.01 * want) << avg;
  }
}

TEST(RobotDistanceFit, NoisySamplesFitToTheNoiseLevel) {
  const robot::RobotDistanceFit truth{0.05, 3000.0, 1.2};
  const auto fit = fit_distance_curve(samples_of(truth, 0.10, 5));
  ASSERT_TRUE(fit.ok());
  EXPECT_EQ(fit->samples, 200);
  EXPECT_LT(fit->rms_relative_error, 0.12);
  EXPECT_GT(fit->rms_relative_error, 0.07);
  EXPECT_NEAR(robot::visual_distance_m(fit->fit, 150.0), robot::visual_distance_m(truth, 150.0),
              0.05 * robot::visual_distance_m(truth, 150.0));
}

TEST(RobotDistanceFit, RefusesTooFewOrNonPositiveSamples) {
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, 0.4}}).ok());
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, 0.4}, {0.0, 0.3}}).ok());
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, -0.4}, {30.0, 0.3}}).ok());
}

}  // namespace
}  // namespace legged::tools
