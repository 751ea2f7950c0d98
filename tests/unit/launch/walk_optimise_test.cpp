// The walk search's pieces: the (1+1)-ES finds a known minimum, never
// accepts an infeasible point and is deterministic; the calibration line
// fit is exact on a line; the walk constraints refuse what they should.
#include "launch/eval/walk_optimise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "launch/eval/walk_calibration.h"
#include "launch/eval/walk_optimise_es.h"

namespace legged::eval {
namespace {

namespace pw = legged::robot::pwalk;

// A shifted, badly scaled quadratic with its minimum 0 at (3, -2, 0.5).
std::optional<double> bowl(const std::vector<double>& x) {
  return std::pow(x[0] - 3.0, 2) + 10.0 * std::pow(x[1] + 2.0, 2) + 0.5 * std::pow(x[2] - 0.5, 2);
}

TEST(OnePlusOneEs, FindsTheMinimumOfAQuadraticInABox) {
  EsSettings s;
  s.evaluations = 2000;
  s.seed = 7;
  const EsResult r = minimise_one_plus_one(bowl, {-8.0, 8.0, -8.0}, {-10, -10, -10}, {10, 10, 10}, s);
  EXPECT_EQ(r.evaluations, 2000);
  EXPECT_NEAR(r.best_x[0], 3.0, 1e-3);
  EXPECT_NEAR(r.best_x[1], -2.0, 1e-3);
  EXPECT_NEAR(r.best_x[2], 0.5, 1e-3);
  EXPECT_LT(r.best_value, 1e-6);
  for (size_t i = 1; i < r.improvements.size(); ++i) {
    EXPECT_LT(r.improvements[i].value, r.improvements[i - 1].value);
  }
}

TEST(OnePlusOneEs, MinimumOnTheBoxEdgeAndInfeasiblePointsNeverAccepted) {
  // Unconstrained minimum at x = -5 lies outside the box [-1, 4]; points
  // with x < 0.5 are infeasible: the best is the feasible edge x = 0.5.
  const Objective f = [](const std::vector<double>& x) -> std::optional<double> {
    if (x[0] < 0.5) return std::nullopt;
    return std::pow(x[0] + 5.0, 2);
  };
  EsSettings s;
  s.evaluations = 600;
  const EsResult r = minimise_one_plus_one(f, {3.5}, {-1.0}, {4.0}, s);
  EXPECT_GE(r.best_x[0], 0.5);
  EXPECT_NEAR(r.best_x[0], 0.5, 1e-3);
  EXPECT_LT(r.feasible, r.evaluations);  // some children were infeasible
}

TEST(OnePlusOneEs, SameSeedSameResultOtherSeedOtherPath) {
  EsSettings s;
  s.evaluations = 80;
  const EsResult a = minimise_one_plus_one(bowl, {0, 0, 0}, {-10, -10, -10}, {10, 10, 10}, s);
  const EsResult b = minimise_one_plus_one(bowl, {0, 0, 0}, {-10, -10, -10}, {10, 10, 10}, s);
  EXPECT_EQ(a.best_x, b.best_x);
  s.seed = 2;
  const EsResult c = minimise_one_plus_one(bowl, {0, 0, 0}, {-10, -10, -10}, {10, 10, 10}, s);
  EXPECT_NE(a.best_x, c.best_x);
}

TEST(OnePlusOneEs, InfeasibleStartIsReportedNotSearched) {
  const Objective never = [](const std::vector<double>&) -> std::optional<double> { return std::nullopt; };
  const EsResult r = minimise_one_plus_one(never, {1.0}, {0.0}, {2.0}, EsSettings());
  EXPECT_EQ(r.evaluations, 1);
  EXPECT_EQ(r.feasible, 0);
}

TEST(WalkCalibrationFit, LineFitIsExactOnALine) {
  const LineFit f = fit_line({-10, -5, 0, 5, 10}, {-7.4, -3.9, -0.4, 3.1, 6.6});
  EXPECT_NEAR(f.gain, 0.7, 1e-12);
  EXPECT_NEAR(f.offset, -0.4, 1e-12);
  const LineFit degenerate = fit_line({2, 2}, {1, 3});
  EXPECT_EQ(degenerate.gain, 1.0);
  EXPECT_EQ(degenerate.offset, 0.0);
}

TEST(WalkSearch, VectorRoundTripAndPgRoundedToAMultipleOfFive) {
  const pw::ParaWalkParams d = pw::default_params(WalkType::kFastTrot);
  const pw::ParaWalkParams back = from_search_vector(to_search_vector(d), d);
  EXPECT_EQ(to_search_vector(back), to_search_vector(d));
  std::vector<double> x = to_search_vector(d);
  x[0] = 47.6;
  EXPECT_EQ(from_search_vector(x, d).pg, 50);
}

TEST(WalkSearch, ConstraintsRefuseInterferingPitchedAndInvalidStances) {
  const WalkOptimiseSpec spec;
  pw::ParaWalkParams p = pw::default_params(WalkType::kFastTrot);
  p.forward_cm = 10.0;
  EXPECT_EQ(static_violation(p, spec), "");
  pw::ParaWalkParams close = p;
  close.ffo_mm = -20.0;
  close.bfo_mm = 20.0;  // 130 - 20 - 20 - 100 = -10 mm: the paws collide
  EXPECT_NE(static_violation(close, spec).find("paws"), std::string::npos);
  pw::ParaWalkParams pitched = p;
  pitched.hf_mm = 50.0;
  pitched.hb_mm = 130.0;  // asin(80 / 130) = 38 degrees nose down
  EXPECT_NE(static_violation(pitched, spec).find("pitch"), std::string::npos);
  pw::ParaWalkParams invalid = p;
  invalid.pg = 63;
  EXPECT_NE(static_violation(invalid, spec).find("pg"), std::string::npos);
}

// What the search reports is what its parameters do: the best's speed is
// that of a fresh trial of the best's parameters, they pass every
// constraint, and the search claims an improvement exactly when the best
// is faster than the seed's defaults.
TEST(WalkSearch, TheBestIsWhatItsParametersWalkAndBeatsTheDefaultsWhenItSaysSo) {
  WalkEvalSetup setup;
  setup.measure_s = 3.0;
  WalkOptimiseSpec spec;
  EsSettings es;
  es.evaluations = 12;
  const WalkOptimiseResult r = optimise_walk(setup, spec, es);
  ASSERT_TRUE(r.seed_defaults.feasible) << r.seed_defaults.violation;
  ASSERT_TRUE(r.best.feasible) << r.best.violation;
  EXPECT_EQ(r.search.evaluations, 12);

  const WalkCandidate again = evaluate_walk(setup, spec, r.best.params);
  ASSERT_TRUE(again.feasible) << again.violation;
  EXPECT_EQ(static_violation(r.best.params, spec), "");
  EXPECT_DOUBLE_EQ(again.trial.forward_cm_per_min, r.best.trial.forward_cm_per_min);
  const bool improved = r.search.improvements.size() > 1;  // the first accepted point is x0
  EXPECT_EQ(improved, r.best.trial.forward_cm_per_min > r.seed_defaults.trial.forward_cm_per_min)
      << r.search.improvements.size() << " accepted points; best " << r.best.trial.forward_cm_per_min
      << " cm/min, defaults " << r.seed_defaults.trial.forward_cm_per_min;
}

}  // namespace
}  // namespace legged::eval
