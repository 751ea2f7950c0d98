// The seed's localiser (report 5.1-5.3) on exact and simulated observations.
#include "robot/localisation/seed/seed_localiser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "robot/localisation/seed/seed_update.h"
#include "sim_scenario.h"

namespace legged::robot::localisation {
namespace {

using testing::exact_beacon;

const double kDeg = kPi / 180.0;

TeamLandmarks default_landmarks() { return make_team_landmarks(FieldModel(), true); }

LandmarkObservations beacons(std::initializer_list<BeaconObservation> list) {
  LandmarkObservations o;
  o.beacons = list;
  return o;
}

TEST(SeedLocaliser, SingleBeaconNudgesByTheSeedRateTowardTheCircle) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{0.3, 0.2, 0.5};
  SeedLocaliser loc(lm);
  loc.reset({0.0, -0.2, 0.3});  // confidence 1000
  const BeaconObservation b = exact_beacon(lm, truth, 2, 800.0);
  const Vec2 beacon = lm.beacons_m[2];
  const double before = (Vec2{0.0, -0.2} - beacon).norm();
  loc.observe(beacons({b}));
  EXPECT_EQ(loc.last_update(), SeedUpdate::kSingleBeacon);
  // Confidence 1000 * 0.97 = 970 > 600: rate 0.4; BeaconRate = 800*0.4/(800+970).
  const double r = 800.0 * 0.4 / (800.0 + 970.0);
  const RobotPoseEstimate e = loc.estimate();
  const double after = (Vec2{e.x_m, e.y_m} - beacon).norm();
  EXPECT_NEAR(before - after, r * (before - b.distance_m), 1e-9);
  EXPECT_GT(after, b.distance_m);  // not past the circle
  EXPECT_NEAR(e.confidence, 970.0 * (1 - r) + 800.0 * r, 1e-9);

  // Low confidence: rate 1, BeaconRate = 800 / (800 + cf).
  SeedLocaliser low(lm);  // never reset: confidence 0
  low.odometry(0.0, -0.2, 0.3);
  low.observe(beacons({b}));
  const RobotPoseEstimate l = low.estimate();
  EXPECT_NEAR((Vec2{l.x_m, l.y_m} - beacon).norm(), b.distance_m, 1e-9);  // BeaconRate 1: on the circle
}

TEST(SeedLocaliser, RepeatedSingleBeaconUpdatesConvergeOnTheCircleWithoutOvershoot) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{-0.4, -0.3, 2.0};
  SeedLocaliser loc(lm);
  loc.reset({0.5, 0.5, 1.0});
  const BeaconObservation b = exact_beacon(lm, truth, 5, 600.0);
  double previous = (Vec2{0.5, 0.5} - lm.beacons_m[5]).norm();
  const double sign = previous > b.distance_m ? 1.0 : -1.0;
  for (int i = 0; i < 60; ++i) {
    loc.observe(beacons({b}));
    const RobotPoseEstimate e = loc.estimate();
    const double d = (Vec2{e.x_m, e.y_m} - lm.beacons_m[5]).norm();
    EXPECT_GE(sign * (d - b.distance_m), -1e-12);
    EXPECT_LE(sign * (d - b.distance_m), sign * (previous - b.distance_m) + 1e-12);
    previous = d;
  }
  EXPECT_NEAR(previous, b.distance_m, 1e-3);
}

TEST(SeedLocaliser, TriangulationFromTwoExactLandmarksRecoversThePose) {
  const TeamLandmarks lm = default_landmarks();
  RngStream rng(5, 0);
  double worst_m = 0, worst_rad = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose2D truth{rng.uniform(-1.4, 1.4), rng.uniform(-0.9, 0.9), rng.uniform(-kPi, kPi)};
    const int a = static_cast<int>(rng.below(6));
    const int b = (a + 1 + static_cast<int>(rng.below(5))) % 6;
    const BeaconObservation oa = exact_beacon(lm, truth, a), ob = exact_beacon(lm, truth, b);
    // Nearly collinear with the robot the two crossings merge: skip.
    if (std::abs(std::sin(oa.bearing_rad - ob.bearing_rad)) < 0.05) continue;
    const auto pose =
        triangulate({lm.beacons_m[a], oa.distance_m, oa.bearing_rad}, {lm.beacons_m[b], ob.distance_m, ob.bearing_rad});
    ASSERT_TRUE(pose.has_value());
    worst_m = std::max(worst_m, std::hypot(pose->x_m - truth.x_m, pose->y_m - truth.y_m));
    worst_rad = std::max(worst_rad, std::abs(normalize_angle_rad(pose->heading_rad - truth.heading_rad)));
  }
  std::printf("triangulation worst error over 500 poses: %.2e m, %.2e deg\n", worst_m, worst_rad / kDeg);
  EXPECT_LT(worst_m, 0.01);
  EXPECT_LT(worst_rad, 0.5 * kDeg);
}

TEST(SeedLocaliser, StationaryLandmarksFromConsecutiveImagesTriangulate) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{0.2, -0.4, 0.7};
  // The report's rules: a start 1.4 m off with confidence 1000 would be
  // gated by the improvements (tested below).
  SeedLocaliser loc(lm, SeedLocaliserParams::seed_only());
  loc.reset({-0.8, 0.5, -1.0});
  loc.odometry(0, 0, 0);
  loc.observe(beacons({exact_beacon(lm, truth, 0)}));
  EXPECT_EQ(loc.last_update(), SeedUpdate::kSingleBeacon);
  loc.odometry(0, 0, 0);  // still standing: the array keeps beacon 0
  loc.observe(beacons({exact_beacon(lm, truth, 2)}));
  EXPECT_EQ(loc.last_update(), SeedUpdate::kTriangulation);
  const RobotPoseEstimate e = loc.estimate();
  EXPECT_NEAR(e.x_m, truth.x_m, 1e-6);
  EXPECT_NEAR(e.y_m, truth.y_m, 1e-6);
  EXPECT_NEAR(normalize_angle_rad(e.heading_rad - truth.heading_rad), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(e.confidence, 800.0);
}

TEST(SeedLocaliser, MotionClearsTheTriangulationArray) {
  const TeamLandmarks lm = default_landmarks();
  Pose2D truth{0.2, -0.4, 0.7};
  // The report's rules: a start 1.4 m off with confidence 1000 would be
  // gated by the improvements (tested below).
  SeedLocaliser loc(lm, SeedLocaliserParams::seed_only());
  loc.reset({-0.8, 0.5, -1.0});
  loc.observe(beacons({exact_beacon(lm, truth, 0)}));
  ASSERT_EQ(loc.stationary_landmarks().size(), 1u);
  loc.odometry(0.01, 0.0, 0.0);
  EXPECT_TRUE(loc.stationary_landmarks().empty());
  truth = truth.moved_by(0.01, 0.0, 0.0);
  loc.observe(beacons({exact_beacon(lm, truth, 2)}));
  EXPECT_EQ(loc.last_update(), SeedUpdate::kSingleBeacon);  // not triangulated from a stale entry
  EXPECT_EQ(loc.stationary_landmarks().size(), 1u);
  loc.odometry(0.0, 0.0, 0.01);  // turning is motion too
  EXPECT_TRUE(loc.stationary_landmarks().empty());
}

TEST(SeedLocaliser, GoalNearCorrectsHeadingOnlyAndFarIsIgnored) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{1.0, 0.1, 0.2};  // 0.51 m from the target goal mouth
  SeedLocaliser loc(lm);
  loc.reset({1.0, 0.1, 0.2 + 10 * kDeg});  // right place, heading 10 degrees off
  LandmarkObservations o;
  GoalObservation g;
  g.goal = TeamGoal::kTarget;
  const Vec2 rel = truth.to_relative(lm.target_goal_m);
  g.distance_m = 5.0;  // a wildly wrong distance must not matter
  g.bearing_rad = rel.angle_rad();
  g.confidence = 900;
  o.goals.push_back(g);
  ASSERT_TRUE(loc.near_goal(g));
  loc.observe(o);
  EXPECT_EQ(loc.last_update(), SeedUpdate::kGoalHeading);
  RobotPoseEstimate e = loc.estimate();
  EXPECT_DOUBLE_EQ(e.x_m, 1.0);
  EXPECT_DOUBLE_EQ(e.y_m, 0.1);
  // BeaconRate = 900 * 0.4 / (900 + 970) of the 10 degree error is removed.
  const double r = 900 * 0.4 / 1870.0;
  EXPECT_NEAR(normalize_angle_rad(e.heading_rad - truth.heading_rad), 10 * kDeg * (1 - r), 1e-9);
  EXPECT_DOUBLE_EQ(e.confidence, 970.0);  // decay only

  // Far from the goal (centre of the field): the goal is ignored.
  SeedLocaliser far(lm);
  far.reset({-0.3, 0.0, 0.3});
  g.bearing_rad = 0.0;
  o.goals = {g};
  ASSERT_FALSE(far.near_goal(g));
  far.observe(o);
  EXPECT_EQ(far.last_update(), SeedUpdate::kNone);
  EXPECT_DOUBLE_EQ(far.estimate().heading_rad, 0.3);

  // A goal filling the image counts as near whatever the estimate says.
  g.box_width_px = 80;
  g.box_height_px = 40;
  EXPECT_TRUE(far.near_goal(g));
}

TEST(SeedLocaliser, HeadingUpdateWrapsAroundPlusMinus180) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{0.0, 0.0, -178 * kDeg};
  SeedLocaliser loc(lm);
  loc.reset({0.0, 0.0, 178 * kDeg});
  loc.observe(beacons({exact_beacon(lm, truth, 4, 1000.0)}));
  // 0.4 * 1000 / (1000 + 970) of the 4 degree gap across 180, not of 356.
  const double r = 0.4 * 1000 / 1970.0;
  EXPECT_NEAR(normalize_angle_rad(loc.estimate().heading_rad - (178 + 4 * r) * kDeg), 0.0, 1e-9);
}

TEST(SeedLocaliser, ConfidenceDecaysEveryFrame) {
  SeedLocaliser loc(default_landmarks());
  loc.reset({});
  for (int i = 1; i <= 30; ++i) {
    loc.observe({});
    EXPECT_NEAR(loc.estimate().confidence, 1000.0 * std::pow(0.97, i), 1e-9);
  }
  EXPECT_LT(loc.estimate().confidence, 600.0);
}

TEST(SeedLocaliser, TracksTheScriptedPathFromAWrongStart) {
  testing::Scenario sim;
  SeedLocaliser loc(sim.landmarks());
  loc.reset({0.0, -0.5, 0.0});  // 0.78 m and 90 degrees off
  double sum = 0, worst = 0;
  int n = 0;
  for (int f = 0; f < 500; ++f) {
    const testing::SimFrame frame = sim.step(testing::scripted_motion(f));
    loc.odometry(frame.reported.dx_m, frame.reported.dy_m, frame.reported.dheading_rad);
    loc.observe(frame.observations);
    if (f >= 125) {
      const double err = testing::position_error_m(loc.estimate(), frame.truth);
      sum += err;
      worst = std::max(worst, err);
      ++n;
    }
  }
  std::printf("seed localiser on the scripted path (after 5 s): mean %.3f m, worst %.3f m\n", sum / n, worst);
  EXPECT_LT(sum / n, 0.15);
}

// ---- Beyond the seed: conditioning, gating, field clamp ----

TEST(Triangulation, PairsCloseInBearingAreIllConditionedAndWideOnesWellConditioned) {
  const LandmarkFix a{{1.5, 1.0}, 1.0, 0.40};
  EXPECT_FALSE(well_conditioned(a, {{1.5, -1.0}, 1.0, 0.40 - 10 * kDeg}, 25 * kDeg));
  EXPECT_FALSE(well_conditioned(a, {{1.5, -1.0}, 1.0, 0.40 + 170 * kDeg}, 25 * kDeg));  // nearly opposite
  EXPECT_TRUE(well_conditioned(a, {{1.5, -1.0}, 1.0, 0.40 - 40 * kDeg}, 25 * kDeg));
  EXPECT_TRUE(well_conditioned(a, {{1.5, -1.0}, 1.0, 0.40 - 10 * kDeg}, 0.0));  // the seed: every pair
}

TEST(Triangulation, ResidualsAreZeroForAnExactFixAndNameTheMeasurementThatDisagrees) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{0.3, -0.2, 0.4};
  const BeaconObservation oa = exact_beacon(lm, truth, 0), ob = exact_beacon(lm, truth, 2);
  const LandmarkFix a{lm.beacons_m[0], oa.distance_m, oa.bearing_rad},
      b{lm.beacons_m[2], ob.distance_m, ob.bearing_rad};
  const TriangulationResiduals exact = triangulation_residuals(a, b, truth);
  EXPECT_NEAR(exact.distance_m, 0.0, 1e-9);
  EXPECT_NEAR(exact.bearing_rad, 0.0, 1e-9);
  LandmarkFix wrong_bearing = b;
  wrong_bearing.bearing_rad += 20 * kDeg;
  const auto fix = triangulate(a, wrong_bearing);
  ASSERT_TRUE(fix.has_value());
  EXPECT_GT(triangulation_residuals(a, wrong_bearing, *fix).bearing_rad, 5 * kDeg);
  LandmarkFix short_a = a, short_b = b;
  short_a.distance_m = short_b.distance_m = 0.3;  // 1.55 m apart: the circles cannot meet
  const auto miss = triangulate(short_a, short_b);
  ASSERT_TRUE(miss.has_value());
  EXPECT_GT(triangulation_residuals(short_a, short_b, *miss).distance_m, 0.3);
}

TEST(SeedLocaliser, AnIllConditionedPairIsRefusedAndAWellConditionedOneUsed) {
  const TeamLandmarks lm = default_landmarks();
  // Beacons 0 (corner) and 2 (halfway) on the +y side, seen from the far
  // -y corner: about 22 degrees apart in bearing.
  const Pose2D far{-1.3, -0.9, 0.6};
  const BeaconObservation b0 = exact_beacon(lm, far, 0), b1 = exact_beacon(lm, far, 2);
  ASSERT_LT(std::abs(std::sin(b0.bearing_rad - b1.bearing_rad)), std::sin(25 * kDeg));
  SeedLocaliser loc(lm);
  loc.reset(far);
  loc.observe(beacons({b0, b1}));
  EXPECT_NE(loc.last_update(), SeedUpdate::kTriangulation);
  EXPECT_EQ(loc.frame_stats().triangulations_refused, 1);
  // The report's rules triangulate the same pair.
  SeedLocaliser seed_only(lm, SeedLocaliserParams::seed_only());
  seed_only.reset(far);
  seed_only.observe(beacons({b0, b1}));
  EXPECT_EQ(seed_only.last_update(), SeedUpdate::kTriangulation);

  // Two beacons wide apart in bearing: used, and the fix is exact.
  const Pose2D truth{0.0, 0.0, 0.5};
  const BeaconObservation w0 = exact_beacon(lm, truth, 0), w2 = exact_beacon(lm, truth, 2);
  ASSERT_GT(std::abs(std::sin(w0.bearing_rad - w2.bearing_rad)), std::sin(25 * kDeg));
  SeedLocaliser wide(lm);
  wide.reset({0.1, 0.1, 0.45});
  wide.observe(beacons({w0, w2}));
  EXPECT_EQ(wide.last_update(), SeedUpdate::kTriangulation);
  EXPECT_EQ(wide.frame_stats().triangulations_refused, 0);
  EXPECT_NEAR(wide.estimate().x_m, truth.x_m, 1e-6);
  EXPECT_NEAR(wide.estimate().y_m, truth.y_m, 1e-6);
}

TEST(SeedLocaliser, ATriangulationFarFromATrustedEstimateIsRefused) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D truth{0.0, 0.0, 0.5};
  SeedLocaliser loc(lm);
  loc.reset({0.6, 0.4, 0.5});  // 0.7 m off, confidence 1000
  loc.observe(beacons({exact_beacon(lm, truth, 0), exact_beacon(lm, truth, 2)}));
  EXPECT_NE(loc.last_update(), SeedUpdate::kTriangulation);
  EXPECT_EQ(loc.frame_stats().triangulations_refused, 1);
}

TEST(LandmarkGate, ASightingFarFromThePredictionIsInconsistentOnlyWhileTheEstimateIsTrusted) {
  const Vec2 beacon{1.5, 1.0};
  const Pose2D estimate{0.0, 0.0, 0.0};
  const double d = beacon.norm(), bearing = beacon.angle_rad();
  const LandmarkGate gate{300.0, 0.3, 0.2, 30 * kDeg};
  EXPECT_TRUE(landmark_consistent(beacon, d * 1.1, bearing + 5 * kDeg, estimate, 900.0, gate));
  EXPECT_FALSE(landmark_consistent(beacon, d * 1.8, bearing, estimate, 900.0, gate));
  EXPECT_FALSE(landmark_consistent(beacon, d, bearing + 60 * kDeg, estimate, 900.0, gate));
  EXPECT_TRUE(landmark_consistent(beacon, d * 1.8, bearing + 60 * kDeg, estimate, 200.0, gate));  // not trusted
}

TEST(SeedLocaliser, AnOutlierBeaconIsGatedAndLetInOnceTheConfidenceHasDecayed) {
  const TeamLandmarks lm = default_landmarks();
  const Pose2D believed{-0.5, 0.0, 0.0};
  const Pose2D truth{0.7, 0.3, 0.0};  // kidnapped 1.2 m away
  SeedLocaliser loc(lm);
  loc.reset(believed);
  const BeaconObservation b = exact_beacon(lm, truth, 0, 800.0);
  loc.observe(beacons({b}));
  EXPECT_EQ(loc.frame_stats().beacons_gated, 1);
  EXPECT_EQ(loc.last_update(), SeedUpdate::kNone);
  EXPECT_DOUBLE_EQ(loc.estimate().x_m, believed.x_m);
  // Contradicted frame after frame, the confidence decays below the gate.
  int frames = 1;
  while (loc.last_update() != SeedUpdate::kSingleBeacon && frames < 200) {
    loc.observe(beacons({b}));
    ++frames;
  }
  EXPECT_EQ(loc.last_update(), SeedUpdate::kSingleBeacon);
  EXPECT_LT(frames, 60);  // 0.97^n * 1000 < 300: n = 40 frames, 1.6 s
  // A consistent beacon is used at once.
  SeedLocaliser near(lm);
  near.reset(truth.moved_by(0.05, 0.0, 0.0));
  near.observe(beacons({b}));
  EXPECT_EQ(near.frame_stats().beacons_gated, 0);
  EXPECT_EQ(near.last_update(), SeedUpdate::kSingleBeacon);
}

TEST(SeedLocaliser, OdometryIntoAWallIsClampedToTheField) {
  const TeamLandmarks lm = default_landmarks();
  SeedLocaliser loc(lm);
  loc.reset({0.0, 0.9, kPi / 2});
  for (int i = 0; i < 20; ++i) loc.odometry(0.02, 0.0, 0.0);  // 0.4 m "through" the side wall
  EXPECT_DOUBLE_EQ(loc.estimate().y_m, lm.half_width_m);
  SeedLocaliser seed_only(lm, SeedLocaliserParams::seed_only());
  seed_only.reset({0.0, 0.9, kPi / 2});
  for (int i = 0; i < 20; ++i) seed_only.odometry(0.02, 0.0, 0.0);
  EXPECT_NEAR(seed_only.estimate().y_m, 1.3, 1e-9);
}

}  // namespace
}  // namespace legged::robot::localisation
