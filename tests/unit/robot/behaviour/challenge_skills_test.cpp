// The challenge skills (seed 9.2.2) one tick at a time on constructed world
// states: what each commands and when each ends.
#include "robot/behaviour/challenge/challenge_skills.h"

#include <gtest/gtest.h>

#include <cmath>

#include "behaviour_test_world.h"
#include "challenge_skill_fixture.h"

namespace legged::robot::challenge {
namespace {

class ChallengeSkillsTest : public testing::ChallengeSkillFixture {
 protected:
  ChallengeSkillsTest() : ChallengeSkillFixture(striker_params(FieldModel{})) {}
  SkillInputs inputs(const WorldState& w, const Vec2& defence_team = {0.75, 0.0}) {
    return inputs_for(w, std::nullopt, defence_team);
  }
};
TEST_F(ChallengeSkillsTest, WalkAlongReachesTheEllipseOfStepMaxima) {
  // Straight ahead: the full forward step; straight left: the full left step.
  WalkCommand ahead = walk_along({1.0, 0.0}, 0.0, ctx_);
  EXPECT_NEAR(ahead.forward_m_per_step, ctx_.walk.max_forward_m_per_step, 1e-9);
  WalkCommand left = walk_along({0.0, 1.0}, 0.0, ctx_);
  EXPECT_NEAR(left.left_m_per_step, ctx_.walk.max_left_m_per_step, 1e-9);
  // Diagonal: on the ellipse, proportional to the vector.
  WalkCommand diag = walk_along({1.0, 1.0}, 0.0, ctx_);
  const double fx = diag.forward_m_per_step / ctx_.walk.max_forward_m_per_step;
  const double ly = diag.left_m_per_step / ctx_.walk.max_left_m_per_step;
  EXPECT_NEAR(fx * fx + ly * ly, 1.0, 1e-6);
  EXPECT_NEAR(diag.forward_m_per_step, diag.left_m_per_step, 1e-9);
}

TEST_F(ChallengeSkillsTest, PosDefenseWalksTowardTheDefensivePositionAndPansTheHead) {
  SkillMemory m;
  const SkillInputs in = inputs(testing::world_without_ball({-0.5, 0.3, 0.0}));
  double min_pan = 1.0, max_pan = -1.0;
  for (int i = 0; i < 2 * kPanSweepTicks; ++i) {
    const SkillStep s = step_skill(ChallengeSkill::kPosDefense, in, &m);
    EXPECT_GT(s.walk.forward_m_per_step, 0.0);
    EXPECT_LT(s.walk.left_m_per_step, 0.0);  // the position is to the robot's right
    min_pan = std::min(min_pan, s.walk.head_pan_rad);
    max_pan = std::max(max_pan, s.walk.head_pan_rad);
  }
  EXPECT_NEAR(min_pan, -kPanSweepRad, 0.05);
  EXPECT_NEAR(max_pan, kPanSweepRad, 0.05);
}

TEST_F(ChallengeSkillsTest, FindBuBacksUpFiveStepsUnlessTheBallIsSeen) {
  SkillMemory m;
  const SkillInputs in = inputs(testing::world_without_ball({0.5, 0.0, 0.0}));
  const int ticks = kFindBackSteps * ctx_.ticks_per_step();
  for (int i = 0; i < ticks - 1; ++i) {
    const SkillStep s = step_skill(ChallengeSkill::kFindBu, in, &m);
    ASSERT_EQ(s.result, SkillResult::kRunning) << i;
    EXPECT_LT(s.walk.forward_m_per_step, 0.0);
  }
  EXPECT_EQ(step_skill(ChallengeSkill::kFindBu, in, &m).result, SkillResult::kDone);
  SkillMemory fresh;
  EXPECT_EQ(step_skill(ChallengeSkill::kFindBu, inputs(testing::world_at({0.5, 0.0, 0.0}, {0.9, 0.0})), &fresh).result,
            SkillResult::kFailed);
}

TEST_F(ChallengeSkillsTest, FindTurnTurnsTowardTheBelievedBallForAFullTurn) {
  SkillMemory m;
  WorldState w = testing::world_at({0.5, 0.0, 0.0}, {0.5, -0.6}, /*ball_seen=*/false);  // on the right
  const SkillInputs in = inputs(w);
  int ticks = 0;
  SkillStep s;
  do {
    s = step_skill(ChallengeSkill::kFindTurn, in, &m);
    EXPECT_LT(s.walk.turn_ccw_rad_per_step, 0.0);  // clockwise, toward the right
    ++ticks;
  } while (s.result == SkillResult::kRunning && ticks < 10000);
  EXPECT_EQ(s.result, SkillResult::kDone);
  const double turned = ticks * ctx_.walk.max_turn_rad_per_step / ctx_.ticks_per_step();
  EXPECT_GE(turned, 2.0 * kPi);
  EXPECT_LT(turned, 2.0 * kPi + ctx_.walk.max_turn_rad_per_step);
}

TEST_F(ChallengeSkillsTest, GainConfidenceStandsUntilConfidentThenLooksBackAtTheBall) {
  SkillMemory m;
  WorldState w = testing::world_at({-0.5, 0.0, 0.0}, {0.0, 0.5});
  w.pose_confidence = 50;
  SkillStep s = step_skill(ChallengeSkill::kGainConfidence, inputs(w), &m);
  EXPECT_EQ(s.result, SkillResult::kRunning);
  EXPECT_EQ(s.walk.forward_m_per_step, 0.0);
  w.pose_confidence = params_.confident;
  for (int i = 0; i < kLookBackTicks - 1; ++i) {
    s = step_skill(ChallengeSkill::kGainConfidence, inputs(w), &m);
    ASSERT_EQ(s.result, SkillResult::kRunning);
    EXPECT_GT(s.walk.head_pan_rad, 0.3);  // the ball is ahead-left
  }
  EXPECT_EQ(step_skill(ChallengeSkill::kGainConfidence, inputs(w), &m).result, SkillResult::kDone);
}

TEST_F(ChallengeSkillsTest, TouchChestEndsFourStepsAfterTheBallPassesUnderTheChin) {
  SkillMemory m;
  WorldState w = testing::world_at({0.0, 0.0, 0.0}, {0.2, 0.0});
  EXPECT_EQ(step_skill(ChallengeSkill::kTouchChest, inputs(w), &m).result, SkillResult::kRunning);
  w.ball.seen_now = false;
  const int ticks = kTouchSteps * ctx_.ticks_per_step();
  for (int i = 0; i < ticks - 1; ++i) {
    const SkillStep s = step_skill(ChallengeSkill::kTouchChest, inputs(w), &m);
    ASSERT_EQ(s.result, SkillResult::kRunning) << i;
    EXPECT_GT(s.walk.forward_m_per_step, 0.0);
    EXPECT_EQ(s.walk.walk_type, skills::kLowStanceWalkType);
  }
  const SkillStep last = step_skill(ChallengeSkill::kTouchChest, inputs(w), &m);
  EXPECT_EQ(last.result, SkillResult::kDone);
  EXPECT_NEAR(last.walk.head_tilt_rad, ctx_.head.tilt_min_rad, 1e-9);
}

TEST_F(ChallengeSkillsTest, TouchChestFailsWhenTheBallReappearsFarAway) {
  SkillMemory m;
  WorldState w = testing::world_at({0.0, 0.0, 0.0}, {0.2, 0.0}, /*ball_seen=*/false);
  step_skill(ChallengeSkill::kTouchChest, inputs(w), &m);
  w = testing::world_at({0.0, 0.0, 0.0}, {0.8, 0.0});
  EXPECT_EQ(step_skill(ChallengeSkill::kTouchChest, inputs(w), &m).result, SkillResult::kFailed);
}

TEST_F(ChallengeSkillsTest, ChinWalkTurnsGentlyToTheGoalWhileTheBallIsFelt) {
  SkillMemory m;
  const WorldState w = testing::world_at({0.0, 0.0, kPi / 2.0}, {0.0, 0.15}, /*ball_seen=*/false);
  SkillInputs in = inputs(w);
  in.sensors.mouth_load = 0.6;
  const SkillStep s = step_skill(ChallengeSkill::kChinWalk, in, &m);
  EXPECT_EQ(s.result, SkillResult::kRunning);
  EXPECT_NEAR(s.walk.turn_ccw_rad_per_step, -kChinTurnRad, 1e-9);  // the goal is to the right
  EXPECT_GT(s.walk.forward_m_per_step, 0.0);
  EXPECT_NEAR(s.walk.mouth_rad, kChinMouthRad, 1e-9);
}

TEST_F(ChallengeSkillsTest, ChinWalkFailsWhenTheBallIsNoLongerFelt) {
  SkillMemory m;
  const SkillInputs in = inputs(testing::world_at({0.0, 0.0, 0.0}, {0.15, 0.0}, false));
  SkillStep s;
  for (int i = 0; i <= ctx_.ticks_per_step(); ++i) {
    s = step_skill(ChallengeSkill::kChinWalk, in, &m);
    if (i < ctx_.ticks_per_step()) {
      ASSERT_EQ(s.result, SkillResult::kRunning) << i;
    }
  }
  EXPECT_EQ(s.result, SkillResult::kFailed);
}

TEST_F(ChallengeSkillsTest, ChinWalkIsDoneWhenTheGoalIsCloseAndLinedUp) {
  SkillMemory m;
  SkillInputs in = inputs(testing::world_at({field_.half_length_m() - 0.6, 0.05, 0.0}, {1.0, 0.05}, false));
  in.sensors.chin_switch = true;
  EXPECT_EQ(step_skill(ChallengeSkill::kChinWalk, in, &m).result, SkillResult::kDone);
}

TEST_F(ChallengeSkillsTest, AlignStepsSidewaysToShrinkTheLineUpError) {
  SkillMemory m;
  // Robot below the ball, facing it (+y); the ball-goal direction lies
  // clockwise of the robot-ball one (a negative error): step left.
  const WorldState w = testing::world_at({0.8, -0.3, kPi / 2.0}, {0.8, -0.1});
  const SkillInputs in = inputs(w);
  const double err = line_up_error_rad(w.ball.relative_m, in.line_up_m);
  const SkillStep s = step_skill(ChallengeSkill::kAlign, in, &m);
  EXPECT_EQ(s.result, SkillResult::kRunning);
  ASSERT_LT(err, 0.0);
  EXPECT_GT(s.walk.left_m_per_step, 0.0);
  // After that sideways step (and turning to face the ball) the error is smaller.
  const Vec2 stepped = w.pose_team.to_parent({0.0, 0.02});
  const Pose2D moved{stepped.x, stepped.y, w.pose_team.heading_rad};
  const Vec2 ball_after = moved.to_relative(w.ball.field_m);
  const Vec2 aim_after = moved.to_relative({field_.half_length_m(), 0.0});
  EXPECT_LT(std::abs(line_up_error_rad(ball_after, aim_after)), std::abs(err));
}

TEST_F(ChallengeSkillsTest, ShootKicksForTheKickTicks) {
  SkillMemory m;
  const SkillInputs in = inputs(testing::world_at({0.0, 0.0, 0.0}, {0.13, 0.0}, false));
  SkillStep s;
  int ticks = 0;
  do {
    s = step_skill(ChallengeSkill::kShoot, in, &m);
    EXPECT_EQ(s.walk.walk_type, WalkType::kKick);
    ++ticks;
  } while (s.result == SkillResult::kRunning && ticks < 100);
  EXPECT_EQ(ticks, skills::kKickTicks);
}

}  // namespace
}  // namespace legged::robot::challenge

namespace legged::robot::challenge {
namespace {

TEST(LineUpPoint, TheAimInTheOpenAlongTheWallNearASideAndAlongTheGoalLineNearTheEnd) {
  const FieldModel f;
  const Vec2 aim{f.half_length_m(), 0.0};
  EXPECT_EQ(line_up_point({0.3, 0.2}, aim, f).x, aim.x);
  const Vec2 side = line_up_point({0.3, -f.half_width_m() + 0.2}, aim, f);
  EXPECT_GT(side.x, 0.3);
  EXPECT_NEAR(side.y, -f.half_width_m() + 0.2, 1e-9);  // straight up the wall
  const Vec2 corner = line_up_point({f.half_length_m() - 0.2, -0.7}, aim, f);
  EXPECT_NEAR(corner.y, 0.0, 1e-9);  // along the goal line toward the mouth
  EXPECT_NEAR(corner.x, f.half_length_m() - 0.2, 1e-9);
}

}  // namespace
}  // namespace legged::robot::challenge
