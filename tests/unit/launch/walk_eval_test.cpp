// The walk evaluation harness: the seed's parameters give the seed's
// speeds out of the leg model, and the figures are deterministic.
#include "launch/eval/walk_eval.h"

#include <gtest/gtest.h>

namespace legged::eval {
namespace {

WalkTrialSpec find(const std::string& name) {
  for (const WalkTrialSpec& t : default_walk_trials()) {
    if (t.name == name) return t;
  }
  ADD_FAILURE() << name;
  return {};
}

TEST(WalkEval, SeedParametersGiveTheSeedsSpeedsWithin15Percent) {
  WalkEvalSetup setup;
  const WalkTrialResult fast = run_walk_trial(setup, find("fast_trot_forward"));
  const WalkTrialResult trot = run_walk_trial(setup, find("trot_forward"));
  EXPECT_NEAR(fast.forward_cm_per_min, 1200.0, 0.15 * 1200.0);
  EXPECT_NEAR(trot.forward_cm_per_min, 850.0, 0.15 * 850.0);
  EXPECT_GT(fast.forward_cm_per_min, trot.forward_cm_per_min);
}

// The speeds come out of the paws: a body moved by its legs loses what its
// paws slip on the carpet, in proportion (the stride kept is 1 - slip); a
// body given its speed directly would not notice the slip.
TEST(WalkEval, TheSpeedIsWhatThePawsDoNotSlip) {
  WalkEvalSetup setup;
  setup.measure_s = 6.0;
  setup.physics.walk_speed_noise_fraction = 0.0;
  setup.physics.walk_turn_noise_fraction = 0.0;
  setup.physics.leg_slip_fraction = 0.0;
  const double grip = run_walk_trial(setup, find("trot_forward")).forward_cm_per_min;
  setup.physics.leg_slip_fraction = 0.4;
  const double slipping = run_walk_trial(setup, find("trot_forward")).forward_cm_per_min;
  ASSERT_GT(grip, 0.0);
  EXPECT_NEAR(slipping / grip, 0.6, 0.03) << grip << " cm/min gripping, " << slipping << " slipping";
}

TEST(WalkEval, SlowMotorsLoseSpeedAndTheSameSetupGivesTheSameFigures) {
  WalkEvalSetup setup;
  setup.measure_s = 4.0;
  const WalkTrialResult a = run_walk_trial(setup, find("trot_forward"));
  const WalkTrialResult b = run_walk_trial(setup, find("trot_forward"));
  EXPECT_EQ(a.forward_cm_per_min, b.forward_cm_per_min);
  EXPECT_EQ(a.odometry_position_error_m, b.odometry_position_error_m);
  setup.physics.leg_joint_max_speed_dps = 150.0;  // too slow for the trot's swing
  const WalkTrialResult slow = run_walk_trial(setup, find("trot_forward"));
  EXPECT_GT(slow.forward_cm_per_min, 0.0);
  EXPECT_LT(slow.forward_cm_per_min, 0.9 * a.forward_cm_per_min);
}

TEST(WalkEval, TurningOnTheSpotTurnsAndOdometryOverstatesIt) {
  WalkEvalSetup setup;
  setup.measure_s = 4.0;
  const WalkTrialResult r = run_walk_trial(setup, find("trot_turn"));
  EXPECT_GT(r.turn_deg_per_s, 20.0);
  EXPECT_GT(r.odometry_heading_error_deg, 0.0);  // PWalk strokes paws on the joint circle (LOCUS.md)
}

}  // namespace
}  // namespace legged::eval
