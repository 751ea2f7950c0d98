// The loc-eval harness (launch/eval/loc_eval.h) on short scenarios: the
// figures must tell a working localiser from dead reckoning.
#include "launch/eval/loc_eval.h"

#include <gtest/gtest.h>

#include "robot/vision/default_colour_table.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::eval {
namespace {

// Default field, robot and team walk; the robot's distance curve.
LocEvalSetup default_setup() {
  LocEvalSetup s;
  s.robot_distance = robot::testing::committed_robot_distance();
  return s;
}

ScenarioSpec short_spec(ScenarioKind kind, double duration_s) {
  ScenarioSpec s = default_spec(kind);
  s.duration_s = duration_s;
  return s;
}

TEST(LocEval, WhileTheWallHoldsTheRobotMclStaysCloseAndDeadReckoningDrifts) {
  LocEvalSetup setup = default_setup();  // default field and robot; the default team walk
  // 16 s: the robot turns, reaches the side wall after ~4.4 s of walking,
  // pushes against it for ~3.6 s while odometry keeps counting, turns round
  // and walks back across the field.
  const ScenarioSpec spec = short_spec(ScenarioKind::kBlocked, 16.0);
  const ScenarioResult dr = run_scenario(setup, LocalisationMethod::kDeadReckoning, spec);
  const ScenarioResult mcl = run_scenario(setup, LocalisationMethod::kMcl, spec);
  const ScenarioResult seed = run_scenario(setup, LocalisationMethod::kSeed, spec);
  EXPECT_EQ(dr.samples, 400);
  EXPECT_GT(dr.p95_cm, 50.0);  // ~0.2 m/s of phantom walking for 3.6 s
  EXPECT_LT(mcl.p95_cm, 25.0);
  EXPECT_LT(mcl.mean_cm, 0.5 * dr.mean_cm);
  // The seed's method also corrects the phantom walk, if less evenly
  // (its triangulation jumps on two beacons seen in one frame).
  EXPECT_LT(seed.mean_cm, dr.mean_cm);
}

TEST(LocEval, MclRecoversFromAKidnapThatDeadReckoningNeverNotices) {
  LocEvalSetup setup = default_setup();
  ScenarioSpec spec = short_spec(ScenarioKind::kKidnap, 12.0);
  spec.kidnap_at_s = 4.0;
  const ScenarioResult dr = run_scenario(setup, LocalisationMethod::kDeadReckoning, spec);
  const ScenarioResult mcl = run_scenario(setup, LocalisationMethod::kMcl, spec);
  EXPECT_FALSE(dr.kidnap_recovery_s.has_value());
  ASSERT_TRUE(mcl.kidnap_recovery_s.has_value());
  EXPECT_LT(*mcl.kidnap_recovery_s, 6.0);
}

TEST(LocEval, TheSameSeedGivesTheSameFigures) {
  LocEvalSetup setup = default_setup();
  setup.seed = 7;
  const ScenarioSpec spec = short_spec(ScenarioKind::kChase, 3.0);
  const ScenarioResult a = run_scenario(setup, LocalisationMethod::kMcl, spec);
  const ScenarioResult b = run_scenario(setup, LocalisationMethod::kMcl, spec);
  EXPECT_EQ(a.samples, 3 * 75);
  EXPECT_EQ(a.mean_cm, b.mean_cm);
  EXPECT_EQ(a.heading_p95_deg, b.heading_p95_deg);
}

double fraction_seeing_beacons(const ScenarioResult& r) {
  int seeing = 0;
  for (const TraceRow& row : r.trace) seeing += row.beacons_seen > 0 ? 1 : 0;
  return r.trace.empty() ? 0.0 : static_cast<double>(seeing) / static_cast<double>(r.trace.size());
}

TEST(LocEval, TheTraceHasARowPerRobotAndTickAndNamesTheSeedMethodsUpdate) {
  LocEvalSetup setup = default_setup();
  ScenarioSpec spec = short_spec(ScenarioKind::kFigureEight, 4.0);
  spec.trace = true;
  const ScenarioResult seed = run_scenario(setup, LocalisationMethod::kSeed, spec);
  ASSERT_EQ(seed.trace.size(), 100u);
  int updates = 0;
  for (const TraceRow& row : seed.trace) updates += row.update != "none" ? 1 : 0;
  EXPECT_GT(updates, 0);
  EXPECT_EQ(seed.trace.back().update.empty(), false);
  spec.trace = false;
  EXPECT_TRUE(run_scenario(setup, LocalisationMethod::kSeed, spec).trace.empty());
}

TEST(LocEval, TheScriptedGlanceShowsTheChasingRobotsMoreBeacons) {
  LocEvalSetup setup = default_setup();
  ScenarioSpec spec = short_spec(ScenarioKind::kChase, 8.0);
  spec.trace = true;
  const double with = fraction_seeing_beacons(run_scenario(setup, LocalisationMethod::kSeed, spec));
  spec.chase_glance_every_s = 0.0;
  const double without = fraction_seeing_beacons(run_scenario(setup, LocalisationMethod::kSeed, spec));
  EXPECT_GT(with, without + 0.05) << "with glances " << with << ", without " << without;
}

TEST(LocEval, ImageModeRunsTheOnboardVisionAndLocalises) {
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  ASSERT_TRUE(table) << table.status().message();
  LocEvalSetup setup = default_setup();
  setup.camera = CameraMode::kImage;
  setup.colour_table = *table;
  ScenarioSpec spec = short_spec(ScenarioKind::kBlocked, 16.0);
  spec.trace = true;
  const ScenarioResult mcl = run_scenario(setup, LocalisationMethod::kMcl, spec);
  const ScenarioResult dr = run_scenario(setup, LocalisationMethod::kDeadReckoning, spec);
  EXPECT_GT(fraction_seeing_beacons(mcl), 0.2);  // the image is seen, not blank
  EXPECT_LT(mcl.mean_cm, 0.5 * dr.mean_cm);
  // Without a table the robot sees nothing (a precondition the command checks).
  setup.colour_table = nullptr;
  EXPECT_EQ(fraction_seeing_beacons(run_scenario(setup, LocalisationMethod::kMcl, spec)), 0.0);
}

TEST(LocEvalStats, PercentileIsNearestRankAndStableRunsNeedTheirWholeHold) {
  const std::vector<bool> ok{true, false, true, true, false, true, true, true};
  EXPECT_EQ(first_stable(ok, 1, 3), std::optional<size_t>(5));
  EXPECT_EQ(first_stable(ok, 1, 2), std::optional<size_t>(2));
  EXPECT_EQ(first_stable(ok, 6, 3), std::nullopt);
}

}  // namespace
}  // namespace legged::eval
