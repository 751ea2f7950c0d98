// The dead-reckoning world model (world_model.h).
#include "robot/localisation/world_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged::robot {
namespace {

Percepts ball_seen_at(Vec2 rel) {
  Percepts p;
  p.ball.seen = true;
  p.ball.position_m = rel;
  p.ball.confidence = 800.0;
  return p;
}

GameState game_in(PlayState s) {
  GameState g;
  g.state = s;
  return g;
}

TEST(RobotWorldModel, KeepsTheBallFieldPositionWhileUnseenAndMovesItRelativeWithOdometry) {
  const FieldModel field;
  DeadReckoningWorldModel wm({TeamColour::kRed, 2}, field);
  wm.update(Percepts(), {}, game_in(PlayState::kSet), 0);
  const Pose2D start = wm.state().pose;
  wm.update(ball_seen_at({0.6, 0.2}), {}, game_in(PlayState::kPlaying), 1);
  const Vec2 ball_field = wm.state().ball.field_m;
  EXPECT_NEAR((ball_field - start.to_parent({0.6, 0.2})).norm(), 0.0, 1e-12);

  // Unseen for ten ticks while walking 0.01 m forward per tick.
  for (int t = 2; t < 12; ++t) wm.update(Percepts(), {0.01, 0.0, 0.0}, game_in(PlayState::kPlaying), t);
  const WorldState& s = wm.state();
  EXPECT_TRUE(s.ball.known);
  EXPECT_FALSE(s.ball.seen_now);
  EXPECT_NEAR((s.ball.field_m - ball_field).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.ball.relative_m.x, 0.5, 1e-9);
  EXPECT_NEAR(s.ball.relative_m.y, 0.2, 1e-9);
  EXPECT_NEAR(s.ball.age_s, 10 * kTickS, 1e-12);
  EXPECT_LT(s.ball.confidence, 800.0);
  EXPECT_NEAR(s.ball.last_sighting.position_m.x, 0.6, 1e-12);

  // Turning in place a quarter turn left puts the ball on the right.
  wm.update(Percepts(), {0.0, 0.0, kPi / 2}, game_in(PlayState::kPlaying), 12);
  EXPECT_NEAR(wm.state().ball.relative_m.x, 0.2, 1e-9);
  EXPECT_NEAR(wm.state().ball.relative_m.y, -0.5, 1e-9);
}

TEST(RobotWorldModel, ReadyAndSetResetThePoseToTheKickoffPlacement) {
  const FieldModel field;
  DeadReckoningWorldModel wm({TeamColour::kBlue, 1}, field);
  wm.update(Percepts(), {}, game_in(PlayState::kReady), 0);
  const Pose2D placed = wm.state().pose;
  EXPECT_DOUBLE_EQ(wm.state().pose_confidence, 1000.0);
  for (int t = 1; t < 20; ++t) wm.update(Percepts(), {0.02, 0.0, 0.05}, game_in(PlayState::kPlaying), t);
  EXPECT_GT((wm.state().pose.position() - placed.position()).norm(), 0.2);
  EXPECT_LT(wm.state().pose_confidence, 1000.0);
  wm.update(Percepts(), {0.02, 0.0, 0.05}, game_in(PlayState::kSet), 20);
  EXPECT_DOUBLE_EQ(wm.state().pose.x_m, placed.x_m);
  EXPECT_DOUBLE_EQ(wm.state().pose.y_m, placed.y_m);
  EXPECT_DOUBLE_EQ(wm.state().pose.heading_rad, placed.heading_rad);
  // The goalie stands in its own half: attacking yellow means standing at -x.
  EXPECT_LT(placed.x_m, 0.0);
}

TEST(RobotWorldModel, GoalsComeFromSightingsElseFromThePose) {
  const FieldModel field;
  DeadReckoningWorldModel wm({TeamColour::kRed, 2}, field);
  GameState g = game_in(PlayState::kPlaying);
  g.team(TeamColour::kRed).attacks_yellow = false;  // target goal: blue, at -x
  wm.update(Percepts(), {}, g, 0);
  const WorldState& s = wm.state();
  const Vec2 blue_rel = s.pose.to_relative(field.goal_centre_m(GoalColour::kBlue));
  EXPECT_FALSE(s.target_goal.seen_now);
  EXPECT_NEAR((s.target_goal.relative_m - blue_rel).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.own_goal.relative_m - s.pose.to_relative(field.goal_centre_m(GoalColour::kYellow))).norm(), 0.0,
              1e-12);

  Percepts p;
  p.blue_goal.seen = true;
  p.blue_goal.position_m = {0.9, -0.3};
  wm.update(p, {}, g, 1);
  EXPECT_TRUE(wm.state().target_goal.seen_now);
  EXPECT_NEAR(wm.state().target_goal.bearing_rad(), std::atan2(-0.3, 0.9), 1e-12);
}

TEST(RobotWorldModel, EnteringReadyForgetsTheBall) {
  const FieldModel field;
  DeadReckoningWorldModel wm({TeamColour::kRed, 3}, field);
  wm.update(ball_seen_at({0.4, 0.0}), {}, game_in(PlayState::kPlaying), 0);
  ASSERT_TRUE(wm.state().ball.known);
  wm.update(Percepts(), {}, game_in(PlayState::kReady), 1);
  EXPECT_FALSE(wm.state().ball.known);
  const Belief b = wm.belief();
  EXPECT_FALSE(b.ball_known);
  EXPECT_DOUBLE_EQ(b.ball_confidence, 0.0);
}

}  // namespace
}  // namespace legged::robot
