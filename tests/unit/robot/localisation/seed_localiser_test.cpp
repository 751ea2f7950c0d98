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
  SeedLocaliser loc(lm);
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
  SeedLocaliser loc(lm);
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

}  // namespace
}  // namespace legged::robot::localisation
