// The collaboration's rules beyond Program 2 on constructed world states:
// where the ball is lined up from (line_up.h: the preferred point and the
// robot's room), where the shooter waits for the pass (pass_receiving.h),
// the aim at the back of the goal, ALIGN keeping its way round, and FINDBU
// stopping at the shooter's line.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviour_test_world.h"
#include "challenge_skill_fixture.h"
#include "robot/behaviour/challenge/challenge_behaviour.h"
#include "robot/behaviour/challenge/challenge_skills.h"
#include "robot/behaviour/challenge/line_up.h"
#include "robot/behaviour/challenge/pass_receiving.h"

namespace legged::robot::challenge {
namespace {

// Where the robot stands to push the ball toward `point`.
Vec2 standing_point(const Vec2& ball, const Vec2& point) {
  return ball - Vec2::from_polar(kLineUpStandM, (point - ball).angle_rad());
}

TEST(LineUpPoint, InACornerTheSideWallRuleWins) {
  const FieldModel f;
  const Vec2 aim{f.half_length_m(), 0.0};
  // Beside the +y wall and near the target goal line (the lead's trial 23):
  // straight up along the wall, not along the goal line from the wall side.
  const Vec2 ball{f.half_length_m() - 0.2, f.half_width_m() - 0.09};
  const Vec2 p = line_up_point(ball, aim, f);
  EXPECT_GT(p.x, ball.x);
  EXPECT_NEAR(p.y, ball.y, 1e-9);
  EXPECT_LT(standing_point(ball, p).y, f.half_width_m());
}

TEST(LineUpRoom, TheFieldLessTheBodyAndTheConfinedHalf) {
  const FieldModel f;
  const LineUpRoom any = line_up_room(f, HalfConfinement::kAny, 0.05);
  EXPECT_NEAR(any.min_x_m, -f.half_length_m() + kBodyClearM, 1e-9);
  EXPECT_NEAR(any.max_abs_y_m, f.half_width_m() - kBodyClearM, 1e-9);
  EXPECT_NEAR(line_up_room(f, HalfConfinement::kFront, 0.05).min_x_m, -0.05, 1e-9);
  EXPECT_NEAR(line_up_room(f, HalfConfinement::kBack, 0.05).max_x_m, 0.05, 1e-9);
  EXPECT_TRUE(any.contains({0.0, 0.0}));
  EXPECT_FALSE(any.contains({f.half_length_m(), 0.0}));
}

TEST(ReachableLineUpPoint, KeepsThePreferredPointWhenTheRobotCanStandBehindTheBall) {
  const FieldModel f;
  const LineUpRoom room = line_up_room(f, HalfConfinement::kAny, 0.05);
  const Vec2 ball{0.3, 0.2}, aim{f.half_length_m(), 0.0};
  const Vec2 p = reachable_line_up_point(ball, aim, room);
  EXPECT_NEAR(p.x, aim.x, 1e-9);
  EXPECT_NEAR(p.y, aim.y, 1e-9);
}

TEST(ReachableLineUpPoint, BallAtTheOwnEndWallIsPushedAlongItNotFromBeyondIt) {
  // The passer's trial 26 (seed 1): ball against the own goal line, the aim
  // the far beacon; standing behind it would be outside the field.
  const FieldModel f;
  const LineUpRoom room = line_up_room(f, HalfConfinement::kBack, 0.05);
  const Vec2 ball{-f.half_length_m() + 0.09, 0.23};
  const Vec2 beacon{f.half_length_m() + 0.05, f.half_width_m() + 0.1};
  ASSERT_FALSE(room.contains(standing_point(ball, beacon)));
  const Vec2 p = reachable_line_up_point(ball, beacon, room);
  EXPECT_TRUE(room.contains(standing_point(ball, p)));
  // The nearest such direction: nearly along the wall (|dx| small), toward +y.
  const Vec2 dir = (p - ball) * (1.0 / (p - ball).norm());
  EXPECT_LT(std::abs(dir.x), 0.2);
  EXPECT_GT(dir.y, 0.9);
}

TEST(ReachableLineUpPoint, TheShooterNeverStandsOverItsHalfwayLine) {
  // The ball just inside the front half by the side wall (trial 15, seed 1):
  // the side rule wants the robot behind it, over the line. The room turns
  // the push diagonally into the wall, the robot on its own side.
  const FieldModel f;
  const LineUpRoom room = line_up_room(f, HalfConfinement::kFront, 0.05);
  const Vec2 ball{0.12, 0.95};
  const Vec2 preferred = line_up_point(ball, {f.half_length_m(), 0.0}, f);
  ASSERT_FALSE(room.contains(standing_point(ball, preferred)));
  const Vec2 p = reachable_line_up_point(ball, preferred, room);
  const Vec2 stand = standing_point(ball, p);
  EXPECT_TRUE(room.contains(stand));
  EXPECT_GE(stand.x, -0.05);
  EXPECT_GT(p.x, ball.x);  // still up the field
  EXPECT_GT(p.y, ball.y);  // into the wall: the ball slides along it
}

TEST(ReachableLineUpPoint, NoDirectionFitsGivesThePreferredPoint) {
  const LineUpRoom none{0.0, -1.0, 1.0};  // empty
  const Vec2 p = reachable_line_up_point({0.0, 0.0}, {1.0, 0.5}, none);
  EXPECT_NEAR(p.x, 1.0, 1e-9);
  EXPECT_NEAR(p.y, 0.5, 1e-9);
}

TEST(PassReceiving, TheBeaconOnTheBallsSideAndThePointOnTheLineToIt) {
  const FieldModel f;
  const Vec2 beacon = f.beacons()[0].position_m;  // yellow, +y
  const Vec2 left = pass_line_beacon_team_m({-0.8, 0.3}, f);
  EXPECT_NEAR(left.x, beacon.x, 1e-9);
  EXPECT_NEAR(left.y, std::abs(beacon.y), 1e-9);
  EXPECT_LT(pass_line_beacon_team_m({-0.8, -0.3}, f).y, 0.0);
  // On the straight line from the ball to the beacon at x = 0.75.
  const Vec2 ball{-0.65, 0.0};
  const Vec2 p = receiving_point_team_m(ball, f, 0.75);
  EXPECT_NEAR(p.x, 0.75, 1e-9);
  const double t = (0.75 - ball.x) / (left.x - ball.x);
  EXPECT_NEAR(p.y, ball.y + t * (left.y - ball.y), 1e-9);
  // Never closer to a side wall than kReceiveWallClearM.
  const Vec2 wide = receiving_point_team_m({-0.3, 0.95}, f, 0.75);
  EXPECT_NEAR(wide.y, f.half_width_m() - kReceiveWallClearM, 1e-9);
}

TEST(PassReceiving, TheShooterWaitsOnThePassLineOnlyWhileTheBallIsInTheBackHalf) {
  const FieldModel f;
  const ChallengeBehaviour shooter(*RobotId::from_wire(3), testing::seed_team().walk, testing::seed_team().behaviour,
                                   RobotModel{}, f, shooter_params(f));
  const ChallengeParams params = shooter_params(f);
  const WorldState back = testing::world_at({0.75, 0.0, kPi}, {-0.8, 0.5});
  const Vec2 wait = shooter.defence_team_of(back);
  const Vec2 expected = receiving_point_team_m({-0.8, 0.5}, f, params.receive_x_m);
  EXPECT_NEAR(wait.x, expected.x, 1e-9);
  EXPECT_NEAR(wait.y, expected.y, 1e-9);
  EXPECT_GT(wait.y, 0.5);  // toward the +y beacon
  const WorldState front = testing::world_at({0.75, 0.0, 0.0}, {0.4, 0.5});
  EXPECT_NEAR(shooter.defence_team_of(front).y, params.defence_team_m.y, 1e-9);
  EXPECT_NEAR(shooter.defence_team_of(testing::world_without_ball({0.5, 0.0, 0.0})).x, params.defence_team_m.x, 1e-9);
  // The passer and the striker never move their defensive position.
  const ChallengeBehaviour passer(*RobotId::from_wire(2), testing::seed_team().walk, testing::seed_team().behaviour,
                                  RobotModel{}, f, passer_params(f));
  EXPECT_NEAR(passer.defence_team_of(back).x, passer_params(f).defence_team_m.x, 1e-9);
}

TEST(GoalAim, TheShooterAimsAtTheBackOfTheGoalTheStrikerAtTheMouth) {
  // Beside the goal line (seed 1 trial 6): the aim is the back of the goal,
  // so the bearing is steeper than the mouth centre's and a shot lined up
  // with it is not one along the goal line.
  const FieldModel f;
  const ChallengeBehaviour shooter(*RobotId::from_wire(3), testing::seed_team().walk, testing::seed_team().behaviour,
                                   RobotModel{}, f, shooter_params(f));
  const WorldState w = testing::world_at({1.41, 0.61, deg_to_rad(-78.0)}, {1.45, 0.47});
  const Vec2 aim_team = w.pose_team.to_parent(shooter.aim_of(w));
  EXPECT_NEAR(aim_team.x, f.half_length_m() + f.def().goal_depth_m * shooter_params(f).aim_behind_mouth_share, 1e-9);
  EXPECT_NEAR(aim_team.y, 0.0, 1e-9);
  // From here the mouth centre lies 8 degrees off the goal line; the back of
  // the goal over 25 degrees: the aim turns more than 15 degrees toward +x.
  EXPECT_GT(shooter.aim_of(w).angle_rad() - w.target_goal.relative_m.angle_rad(), deg_to_rad(15.0));
  // The striker keeps the mouth centre.
  const ChallengeBehaviour striker(*RobotId::from_wire(1), testing::seed_team().walk, testing::seed_team().behaviour,
                                   RobotModel{}, f, striker_params(f));
  EXPECT_NEAR(striker.aim_of(w).x, w.target_goal.relative_m.x, 1e-9);
  EXPECT_NEAR(striker.aim_of(w).y, w.target_goal.relative_m.y, 1e-9);
  // The passer still aims at the beacon (seed 9.2.3).
  const ChallengeBehaviour passer(*RobotId::from_wire(2), testing::seed_team().walk, testing::seed_team().behaviour,
                                  RobotModel{}, f, passer_params(f));
  WorldState pw = testing::world_at({-0.4, 0.5, 0.0}, {-0.2, 0.5});
  for (size_t i = 0; i < pw.beacons.size(); ++i)
    pw.beacons[i].relative_m = pw.pose_team.to_relative(f.beacons()[i].position_m);
  const Vec2 beacon_team = pw.pose_team.to_parent(passer.aim_of(pw));
  EXPECT_NEAR(beacon_team.x, f.beacons()[0].position_m.x, 1e-9);
  EXPECT_NEAR(beacon_team.y, f.beacons()[0].position_m.y, 1e-9);
}

class CollaborationSkillsTest : public testing::ChallengeSkillFixture {
 protected:
  CollaborationSkillsTest() : ChallengeSkillFixture(shooter_params(FieldModel{})) {}
  SkillInputs inputs(const WorldState& w, const Vec2& line_up_team) {
    return inputs_for(w, line_up_team, params_.defence_team_m);
  }
};
TEST_F(CollaborationSkillsTest, AlignKeepsItsWayRoundWhenTheErrorFlipsAtHalfATurn) {
  // The robot exactly on the wrong side of the ball (the passer of trial 19,
  // seed 2): the error is +-180 degrees, its sign flips with belief noise.
  SkillMemory m;
  const Vec2 ball{-1.08, 0.0};
  const WorldState a = testing::world_at({-0.86, 0.01, kPi}, ball);
  const WorldState b = testing::world_at({-0.86, -0.01, kPi}, ball);
  const Vec2 beacon{1.55, 0.0};
  const SkillInputs in_a = inputs(a, beacon);
  const double err_a = line_up_error_rad(a.ball.relative_m, in_a.line_up_m);
  const SkillStep first = step_skill(ChallengeSkill::kAlign, in_a, &m);
  const SkillInputs in_b = inputs(b, beacon);
  const double err_b = line_up_error_rad(b.ball.relative_m, in_b.line_up_m);
  ASSERT_LT(err_a * err_b, 0.0);  // the flip
  const SkillStep second = step_skill(ChallengeSkill::kAlign, in_b, &m);
  ASSERT_NE(first.walk.left_m_per_step, 0.0);
  EXPECT_EQ(first.walk.left_m_per_step > 0.0, second.walk.left_m_per_step > 0.0);
  // A fresh ALIGN on the second state would have gone the other way.
  SkillMemory fresh;
  EXPECT_NE(first.walk.left_m_per_step > 0.0,
            step_skill(ChallengeSkill::kAlign, in_b, &fresh).walk.left_m_per_step > 0.0);
}

TEST_F(CollaborationSkillsTest, FindBuStopsAtTheShootersHalfwayLine) {
  SkillMemory m;
  const SkillInputs at_line = inputs(testing::world_without_ball({-0.01, 0.0, 0.0}), {1.5, 0.0});
  EXPECT_EQ(step_skill(ChallengeSkill::kFindBu, at_line, &m).result, SkillResult::kDone);
  SkillMemory deep;
  const SkillInputs inside = inputs(testing::world_without_ball({0.6, 0.0, 0.0}), {1.5, 0.0});
  EXPECT_EQ(step_skill(ChallengeSkill::kFindBu, inside, &deep).result, SkillResult::kRunning);
  // The striker (no half) backs up its five steps wherever it is.
  params_ = striker_params(field_);
  SkillMemory striker;
  EXPECT_EQ(
      step_skill(ChallengeSkill::kFindBu, inputs(testing::world_without_ball({-0.01, 0.0, 0.0}), {1.5, 0.0}), &striker)
          .result,
      SkillResult::kRunning);
}

}  // namespace
}  // namespace legged::robot::challenge
