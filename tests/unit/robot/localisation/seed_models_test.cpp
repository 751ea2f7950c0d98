// Team frame conversion, the seed's ball model (5.3), the obstacle model
// (9.2.4) and the Percepts adapter.
#include <gtest/gtest.h>

#include <cmath>

#include "common/core/rng.h"
#include "robot/localisation/ball_model.h"
#include "robot/localisation/obstacle_model.h"
#include "robot/localisation/percepts_adapter.h"
#include "robot/localisation/seed/seed_update.h"

namespace legged::robot::localisation {
namespace {

TEST(TeamFrame, AttackingBlueTurnsTheFieldByPiAndConvertsBothWays) {
  const FieldModel field;
  const Pose2D p{0.7, -0.3, 0.4};
  EXPECT_DOUBLE_EQ(convert_field_team(p, true).x_m, 0.7);
  const Pose2D t = convert_field_team(p, false);
  EXPECT_DOUBLE_EQ(t.x_m, -0.7);
  EXPECT_DOUBLE_EQ(t.y_m, 0.3);
  EXPECT_NEAR(normalize_angle_rad(t.heading_rad - (0.4 - kPi)), 0.0, 1e-12);
  const Pose2D back = convert_field_team(t, false);
  EXPECT_NEAR(back.x_m, p.x_m, 1e-12);
  EXPECT_NEAR(normalize_angle_rad(back.heading_rad - p.heading_rad), 0.0, 1e-12);

  for (bool yellow : {true, false}) {
    const TeamLandmarks lm = make_team_landmarks(field, yellow);
    EXPECT_GT(lm.target_goal_m.x, 0.0);  // +x toward the attacked goal
    EXPECT_LT(lm.own_goal_m.x, 0.0);
    // What the robot sees does not depend on the frame.
    for (int i = 0; i < 6; ++i) {
      const Vec2 in_field = p.to_relative(field.beacons()[i].position_m);
      const Vec2 in_team = convert_field_team(p, yellow).to_relative(lm.beacons_m[i]);
      EXPECT_NEAR((in_field - in_team).norm(), 0.0, 1e-12);
    }
  }
}

TEST(BallModel, KeepsTheFieldPositionWhileUnseenAndDerivesRelativeFromThePose) {
  BallModel ball;
  RobotPoseEstimate robot{0.0, 0.0, 0.0, 900};
  ball.update(BallObservation{0.5, 0.0, 800}, robot);
  ASSERT_TRUE(ball.known());
  EXPECT_NEAR(ball.position_m().x, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(ball.confidence(), 800.0);  // first sighting replaces
  // Walk 0.2 m forward and turn left without seeing it.
  robot = {0.2, 0.0, kPi / 2, 900};
  for (int i = 0; i < 10; ++i) ball.update(std::nullopt, robot);
  EXPECT_NEAR(ball.position_m().x, 0.5, 1e-12);
  EXPECT_NEAR(ball.position_m().y, 0.0, 1e-12);
  EXPECT_NEAR(ball.distance_m(robot.pose()), 0.3, 1e-12);
  EXPECT_NEAR(ball.bearing_rad(robot.pose()), -kPi / 2, 1e-12);  // now on the right
  EXPECT_NEAR(ball.confidence(), 800.0 * std::pow(0.95, 10), 1e-9);
}

TEST(BallModel, BlendsASightingWithTheStoredBallLikeThePose) {
  BallModel ball(BallModelParams::seed_only());  // the report's rule for any distance
  const RobotPoseEstimate robot{0.0, 0.0, 0.0, 900};
  ball.update(BallObservation{0.5, 0.0, 1000}, robot);
  ball.update(BallObservation{0.5, kPi / 2, 700}, robot);  // seen at (0, 0.5)
  // Stored confidence 1000 * 0.95 = 950 > 600: rate 0.4.
  const double r = 700 * 0.4 / (700 + 950);
  EXPECT_NEAR(ball.position_m().x, 0.5 * (1 - r), 1e-9);
  EXPECT_NEAR(ball.position_m().y, 0.5 * r, 1e-9);
  EXPECT_NEAR(ball.confidence(), 950 * (1 - r) + 700 * r, 1e-9);
  ball.forget();
  EXPECT_FALSE(ball.known());
}

TEST(BallModel, AFarSightingReplacesTheStoredBallAndANearOneIsBlended) {
  const RobotPoseEstimate robot{0.0, 0.0, 0.0, 900};
  BallModel ball;  // replace_beyond_m 0.3 (beyond the seed)
  ball.update(BallObservation{0.5, 0.0, 1000}, robot);
  ball.update(BallObservation{0.5, kPi / 2, 700}, robot);  // 0.71 m away: kicked
  EXPECT_NEAR(ball.position_m().x, 0.0, 1e-9);
  EXPECT_NEAR(ball.position_m().y, 0.5, 1e-9);
  EXPECT_NEAR(ball.confidence(), 700.0, 1e-9);
  ball.update(BallObservation{0.6, kPi / 2, 700}, robot);  // 0.1 m away: the seed's blend
  const double r = 700 * 0.4 / (700 + 700 * 0.95);
  EXPECT_NEAR(ball.position_m().y, 0.5 * (1 - r) + 0.6 * r, 1e-9);
}

TEST(ObstacleModel, LearningRateIsOneOverSqrtOfObservations) {
  EXPECT_DOUBLE_EQ(ObstacleModel::learning_rate(1), 1.0);
  EXPECT_DOUBLE_EQ(ObstacleModel::learning_rate(4), 0.5);
  EXPECT_DOUBLE_EQ(ObstacleModel::learning_rate(100), 0.1);

  ObstacleModel model;
  const Pose2D robot{-1.0, 0.0, 0.0};
  RngStream rng(21, 0);
  Vec2 expected;
  for (int n = 1; n <= 200; ++n) {
    const double d = 1.0 + rng.normal(0.0, 0.1), b = rng.normal(0.0, 0.05);
    model.observe(ObstacleId::kRed, d, b, robot);
    const double alpha = 1.0 / std::sqrt(static_cast<double>(n));
    expected = expected * (1 - alpha) + robot.to_parent(Vec2::from_polar(d, b)) * alpha;
    ASSERT_NEAR((model.obstacle(ObstacleId::kRed).position_m - expected).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(model.obstacle(ObstacleId::kRed).observations, 200);
  EXPECT_FALSE(model.obstacle(ObstacleId::kBlue).known);
  // Settles near the obstacle's true place (0, 0).
  EXPECT_LT(model.obstacle(ObstacleId::kRed).position_m.norm(), 0.05);
}

TEST(PerceptsAdapter, MapsGoalsToTeamGoalsAndMeasuresFromTheBodyCentre) {
  Percepts p;
  p.yellow_goal.seen = true;
  p.yellow_goal.position_m = {1.0, 1.0};
  p.yellow_goal.confidence = 500;
  BeaconPercept b;
  b.object.seen = true;
  b.object.position_m = {0.0, 2.0};
  b.object.confidence = 300;
  b.beacon_index = 3;
  p.beacons.push_back(b);
  const LandmarkObservations blue = landmarks_from_percepts(p, false);
  ASSERT_EQ(blue.goals.size(), 1u);
  EXPECT_EQ(blue.goals[0].goal, TeamGoal::kOwn);
  EXPECT_NEAR(blue.goals[0].bearing_rad, kPi / 4, 1e-12);
  ASSERT_EQ(blue.beacons.size(), 1u);
  EXPECT_EQ(blue.beacons[0].beacon_index, 3);
  EXPECT_NEAR(blue.beacons[0].distance_m, 2.0, 1e-12);
  EXPECT_EQ(landmarks_from_percepts(p, true).goals[0].goal, TeamGoal::kTarget);
  EXPECT_FALSE(ball_from_percepts(p).has_value());
}

}  // namespace
}  // namespace legged::robot::localisation
