// Program 2 (seed 9.2.1) on constructed inputs and world states: each leaf
// of the tree, the collaboration's overriding rule, and the behaviour's
// runs of skills.
#include <gtest/gtest.h>

#include "behaviour_test_world.h"
#include "robot/behaviour/challenge/challenge_behaviour.h"
#include "robot/behaviour/challenge/striker_tree.h"

namespace legged::robot::challenge {
namespace {

using S = ChallengeSkill;

TreeInputs seen_ball(double robot_x, double ball_x, double distance) {
  TreeInputs t;
  t.ball_lost = false;
  t.robot_x_team_m = robot_x;
  t.ball_x_team_m = ball_x;
  t.ball_distance_m = distance;
  return t;
}

TEST(StrikerTree, BallLostInTheBackHalfGoesToTheDefensivePosition) {
  TreeInputs t;
  t.ball_lost = true;
  t.robot_x_team_m = -0.4;
  EXPECT_EQ(striker_tree(t), run_of(S::kPosDefense));
}

TEST(StrikerTree, BallLostInTheFrontHalfBacksUpTurnsThenGoesToDefence) {
  TreeInputs t;
  t.ball_lost = true;
  t.robot_x_team_m = 0.4;
  EXPECT_EQ(striker_tree(t), run_of(S::kFindBu, S::kFindTurn, S::kPosDefense));
}

TEST(StrikerTree, LowConfidenceLooksForBeaconsFirst) {
  TreeInputs t = seen_ball(-0.5, 0.2, 0.1);
  t.aligned = true;
  t.low_confidence = true;
  EXPECT_EQ(striker_tree(t), run_of(S::kGainConfidence));
}

TEST(StrikerTree, CloseAndAlignedRunsTheShootSequence) {
  TreeInputs t = seen_ball(0.0, 0.2, 0.2);
  t.aligned = true;
  EXPECT_EQ(striker_tree(t), run_of(S::kReachOut, S::kTouchChest, S::kChinWalk, S::kShoot));
}

TEST(StrikerTree, CloseButNotAlignedAligns) {
  TreeInputs t = seen_ball(0.0, 0.2, 0.29);
  t.aligned = false;
  EXPECT_EQ(striker_tree(t), run_of(S::kAlign));
}

TEST(StrikerTree, FarAndNearerTheGoalThanTheBallGoesToTheSide) {
  EXPECT_EQ(striker_tree(seen_ball(0.8, 0.3, 0.5)), run_of(S::kGoSide));
}

TEST(StrikerTree, FarAndBehindTheBallGoesBehindIt) {
  EXPECT_EQ(striker_tree(seen_ball(-0.8, 0.3, 1.1)), run_of(S::kGoBehind));
}

TEST(StrikerTree, ThirtyCentimetresIsNotClose) {
  EXPECT_EQ(striker_tree(seen_ball(-0.1, 0.2, 0.30)), run_of(S::kGoBehind));
}

TEST(StrikerTree, PasserSeeingTheBallInTheFrontHalfGoesHome) {
  TreeInputs t = seen_ball(-0.5, 0.3, 0.8);
  t.stay_in_half = HalfConfinement::kBack;
  EXPECT_TRUE(outside_own_half(t));
  EXPECT_EQ(striker_tree(t), run_of(S::kPosDefense));
  t.ball_x_team_m = -0.1;
  EXPECT_FALSE(outside_own_half(t));
  EXPECT_EQ(striker_tree(t), run_of(S::kGoBehind));
}

TEST(StrikerTree, ShooterOutsideItsHalfGoesHomeEvenWithTheBallClose) {
  TreeInputs t = seen_ball(-0.2, -0.1, 0.1);
  t.aligned = true;
  t.stay_in_half = HalfConfinement::kFront;
  EXPECT_EQ(striker_tree(t), run_of(S::kPosDefense));
}

class ChallengeBehaviourTest : public ::testing::Test {
 protected:
  ChallengeBehaviourTest()
      : behaviour_(*RobotId::from_wire(1), testing::seed_team().walk, testing::seed_team().behaviour,
                   RobotModel{}, FieldModel{},
                   striker_params(FieldModel{})) {}
  ChallengeBehaviour behaviour_;
};

TEST_F(ChallengeBehaviourTest, BehindTheBallFarAwayGoesBehind) {
  const WorldState w = testing::world_at({-1.0, 0.0, 0.0}, {0.3, 0.1});
  EXPECT_EQ(behaviour_.decide(w, testing::playing_inputs()).skill_label(), "challenge.gobehind");
}

TEST_F(ChallengeBehaviourTest, BetweenBallAndGoalGoesToTheSide) {
  const WorldState w = testing::world_at({0.9, 0.0, kPi}, {0.3, 0.0});
  const BehaviourOutput out = behaviour_.decide(w, testing::playing_inputs());
  EXPECT_EQ(out.skill_label(), "challenge.goside");
  // Round the ball, not through it: the step has a sideways part.
  EXPECT_GT(std::abs(out.walk.left_m_per_step), 0.005);
}

TEST_F(ChallengeBehaviourTest, LinedUpCloseBallStartsReachOutAndTheRunContinuesBlind) {
  // Robot at -0.2 facing +x, ball 0.2 ahead on the line to the goal.
  WorldState w = testing::world_at({-0.2, 0.0, 0.0}, {0.0, 0.0});
  EXPECT_EQ(behaviour_.decide(w, testing::playing_inputs()).skill_label(), "challenge.reachout");
  // The run goes on although the ball is now out of sight (the tree would
  // say "ball lost" soon): reach out completes, then touch chest.
  w.ball.seen_now = false;
  w.ball.age_s = 3.0;
  std::string skill;
  for (int i = 0; i < kReachOutTicks; ++i) skill = behaviour_.decide(w, testing::playing_inputs(101 + i)).skill_label();
  EXPECT_EQ(skill, "challenge.touchchest");
}

TEST_F(ChallengeBehaviourTest, CloseButOffLineAligns) {
  // Ball 0.2 ahead, but the goal is behind the robot's left: not lined up.
  const WorldState w = testing::world_at({1.0, -0.6, kPi / 2.0}, {1.0, -0.4});
  EXPECT_EQ(behaviour_.decide(w, testing::playing_inputs()).skill_label(), "challenge.align");
}

TEST_F(ChallengeBehaviourTest, LowConfidenceStandsStillToLocalise) {
  WorldState w = testing::world_at({-1.0, 0.0, 0.0}, {0.3, 0.1});
  w.pose_confidence = 50;
  const BehaviourOutput out = behaviour_.decide(w, testing::playing_inputs());
  EXPECT_EQ(out.skill_label(), "challenge.gainconfidence");
  EXPECT_EQ(out.walk.forward_m_per_step, 0.0);
  EXPECT_EQ(out.walk.left_m_per_step, 0.0);
  EXPECT_EQ(out.walk.turn_ccw_rad_per_step, 0.0);
}

TEST_F(ChallengeBehaviourTest, NotPlayingStands) {
  const WorldState w = testing::world_at({-1.0, 0.0, 0.0}, {0.3, 0.1});
  RobotInputs in = testing::playing_inputs();
  in.game.state = PlayState::kSet;
  EXPECT_EQ(behaviour_.decide(w, in).skill, Skill::kStand);
}

TEST(ChallengeBehaviourPasser, AimsAtTheNearerBeaconBesideTheGoal) {
  const FieldModel field;
  ChallengeBehaviour passer(*RobotId::from_wire(1), testing::seed_team().walk, testing::seed_team().behaviour,
                            RobotModel{}, field, passer_params(field));
  WorldState w = testing::world_at({-0.8, 0.5, 0.0}, {-0.6, 0.5});
  derive_from_pose(field, Percepts{}, &w);
  const Vec2 aim_field = w.pose.to_parent(passer.aim_of(w));
  EXPECT_NEAR(aim_field.x, field.half_length_m(), 0.2);  // level with the target goal line
  EXPECT_GT(aim_field.y, field.half_width_m() - 0.2);    // on the robot's (+y) side
}

}  // namespace
}  // namespace legged::robot::challenge
