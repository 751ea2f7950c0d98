// The seed's update arithmetic (report 5.2, 5.3): rates, the heading
// wrap-around, the perceived position and the goal obstruction guess.
#include "robot/localisation/seed/seed_update.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/rng.h"

namespace legged::robot::localisation {
namespace {

TEST(SeedUpdate, NudgeRateIsPointFourAboveConfidence600AndOneOtherwise) {
  EXPECT_DOUBLE_EQ(nudge_rate(1000.0), 0.4);
  EXPECT_DOUBLE_EQ(nudge_rate(600.1), 0.4);
  EXPECT_DOUBLE_EQ(nudge_rate(600.0), 1.0);
  EXPECT_DOUBLE_EQ(nudge_rate(0.0), 1.0);
}

TEST(SeedUpdate, BeaconRateDividesByTheSumOfConfidencesAndStaysInUnitInterval) {
  EXPECT_DOUBLE_EQ(beacon_rate(800.0, 0.0), 1.0);      // no belief: take the sighting
  EXPECT_DOUBLE_EQ(beacon_rate(400.0, 400.0), 0.5);    // rate 1, equal weights
  EXPECT_DOUBLE_EQ(beacon_rate(1000.0, 1000.0), 0.2);  // rate 0.4, equal weights
  EXPECT_DOUBLE_EQ(beacon_rate(800.0, 700.0), 800.0 * 0.4 / 1500.0);
  EXPECT_DOUBLE_EQ(beacon_rate(0.0, 0.0), 0.0);
  // A product in the denominator would give 800*1/(800*500) = 0.0025.
  EXPECT_NEAR(beacon_rate(800.0, 500.0), 800.0 / 1300.0, 1e-12);
  for (double b = 0; b <= 1200; b += 50) {
    for (double c = 0; c <= 1200; c += 50) {
      const double r = beacon_rate(b, c);
      EXPECT_GE(r, 0.0);
      EXPECT_LE(r, 1.0);
      EXPECT_LE(r, nudge_rate(std::min(c, 1000.0)) + 1e-12);
    }
  }
}

TEST(SeedUpdate, HeadingBlendWrapsAcrossPlusMinus180) {
  const double d = kPi / 180.0;
  // cur 170, tmp -170: tmp += 360 -> 190; halfway is 180.
  EXPECT_NEAR(std::abs(blend_heading_rad(170 * d, -170 * d, 0.5)), kPi, 1e-12);
  // cur -170, tmp 170: cur += 360 -> 190; 190*0.75 + 170*0.25 = 185 -> -175.
  EXPECT_NEAR(blend_heading_rad(-170 * d, 170 * d, 0.25), -175 * d, 1e-12);
  EXPECT_NEAR(blend_heading_rad(179 * d, -179 * d, 0.25), 179.5 * d, 1e-12);
  // Without wrap it is a plain weighted mean.
  EXPECT_NEAR(blend_heading_rad(10 * d, 30 * d, 0.25), 15 * d, 1e-12);
  // The result is always in (-pi, pi].
  RngStream rng(3, 0);
  for (int i = 0; i < 1000; ++i) {
    const double h = blend_heading_rad(rng.uniform(-kPi, kPi), rng.uniform(-kPi, kPi), rng.uniform());
    EXPECT_GT(h, -kPi);
    EXPECT_LE(h, kPi);
  }
}

TEST(SeedUpdate, NudgeMovesTowardTheBeaconCircleAndNeverPastIt) {
  RngStream rng(11, 0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 beacon{rng.uniform(-1.6, 1.6), rng.uniform(-1.1, 1.1)};
    const Vec2 current{rng.uniform(-1.5, 1.5), rng.uniform(-1.0, 1.0)};
    const double measured = rng.uniform(0.05, 3.0);
    const auto perceived = perceived_position_from_landmark(beacon, measured, current);
    ASSERT_TRUE(perceived.has_value());
    EXPECT_NEAR((*perceived - beacon).norm(), measured, 1e-9);
    // Same side of the beacon as the estimate, on the same line.
    EXPECT_NEAR((*perceived - beacon).cross(current - beacon), 0.0, 1e-9);
    EXPECT_GT((*perceived - beacon).dot(current - beacon), 0.0);

    const double r = beacon_rate(rng.uniform(1, 1000), rng.uniform(0, 1000));
    const Vec2 next = blend_position(current, *perceived, r);
    const double before = (current - beacon).norm(), after = (next - beacon).norm();
    const double gap_before = std::abs(before - measured), gap_after = std::abs(after - measured);
    EXPECT_LE(gap_after, gap_before + 1e-12);                     // toward the circle
    EXPECT_GE((after - measured) * (before - measured), -1e-12);  // never past it
    EXPECT_NEAR(gap_after, (1.0 - r) * gap_before, 1e-9);         // by exactly the rate
  }
  EXPECT_FALSE(perceived_position_from_landmark({1, 1}, 0.5, {1, 1}).has_value());
}

TEST(SeedUpdate, GoalBoxGuessExtendsTheShortSideAndTowardTheEdge) {
  // Too low (top cut by an obstruction): height extended to width / 2.
  GoalBoxGuess g = guess_unobstructed_goal_box(40, 10, ImageEdge::kNone);
  EXPECT_DOUBLE_EQ(g.width_px, 40);
  EXPECT_DOUBLE_EQ(g.height_px, 20);
  EXPECT_DOUBLE_EQ(g.centre_shift_px, 0);
  // Too narrow, abutting the left edge: width extended to 2 h, leftward.
  g = guess_unobstructed_goal_box(20, 20, ImageEdge::kLeft);
  EXPECT_DOUBLE_EQ(g.width_px, 40);
  EXPECT_DOUBLE_EQ(g.centre_shift_px, -10);
  g = guess_unobstructed_goal_box(20, 20, ImageEdge::kRight);
  EXPECT_DOUBLE_EQ(g.centre_shift_px, 10);
  // Unobstructed proportions are kept, and so is the confidence.
  g = guess_unobstructed_goal_box(40, 20, ImageEdge::kNone);
  EXPECT_DOUBLE_EQ(g.width_px, 40);
  EXPECT_DOUBLE_EQ(g.height_px, 20);
  EXPECT_DOUBLE_EQ(obstruction_corrected_goal_cf(900, 40, 20, ImageEdge::kNone), 900);
  // The same mass over twice the guessed area halves GoalCF.
  EXPECT_DOUBLE_EQ(obstruction_corrected_goal_cf(900, 40, 10, ImageEdge::kNone), 450);
  EXPECT_DOUBLE_EQ(obstruction_corrected_goal_cf(900, 0, 0, ImageEdge::kNone), 900);
}

}  // namespace
}  // namespace legged::robot::localisation
