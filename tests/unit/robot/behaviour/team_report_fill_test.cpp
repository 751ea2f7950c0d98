// What a robot tells its teammates (team/team_report_fill.h): its ball is
// told where it can be, so teammates do not refuse the whole report.
#include <gtest/gtest.h>

#include "common/field/field_model.h"
#include "robot/behaviour/team/team_report_fill.h"
#include "teamcomm/team_mailbox.h"

namespace legged::robot::team {
namespace {

// The test field: 3 m x 2 m, goal mouth 0.6 m wide and 0.25 m deep.
TEST(TeamReportFill, ABallBeliefBeyondTheWallsIsMovedToTheNearestFieldPoint) {
  const FieldModel field;
  const Vec2 inside = clamp_ball_to_field({0.3, -0.4}, field);
  EXPECT_DOUBLE_EQ(inside.x, 0.3);
  EXPECT_DOUBLE_EQ(inside.y, -0.4);
  const Vec2 side = clamp_ball_to_field({0.5, 2.3}, field);
  EXPECT_DOUBLE_EQ(side.x, 0.5);
  EXPECT_DOUBLE_EQ(side.y, 1.0);
  const Vec2 corner = clamp_ball_to_field({-2.9, -1.8}, field);
  EXPECT_DOUBLE_EQ(corner.x, -1.5) << "beside the goal: the goal line";
  EXPECT_DOUBLE_EQ(corner.y, -1.0);
  const Vec2 goal = clamp_ball_to_field({2.6, 0.1}, field);
  EXPECT_DOUBLE_EQ(goal.x, 1.75) << "in the mouth: the back of the goal";
}

TEST(TeamReportFill, AGoaliesDriftedBallNoLongerGetsItsReportRefused) {
  const FieldModel field;
  const RobotId goalie{TeamColour::kBlue, 1};
  WorldState world;
  world.ball.known = true;
  world.ball.age_s = 3.0;
  Belief belief;
  belief.pose = {1.3, 0.0, kPi};
  belief.pose_confidence = 700;
  belief.ball_known = true;
  belief.ball_m = {0.8, -1.05};  // just beyond the wall: clamped
  const teamcomm::TeamReport near =
      make_team_report(goalie, 200, world, belief, teamcomm::Role::kGoalie, teamcomm::Intention::kNone, field);
  EXPECT_TRUE(near.ball_known);
  EXPECT_DOUBLE_EQ(near.ball_m.y, -1.0);

  belief.ball_m = {0.8, -2.4};  // 1.4 m beyond the wall: a wrong pose's ball
  const teamcomm::TeamReport r =
      make_team_report(goalie, 200, world, belief, teamcomm::Role::kGoalie, teamcomm::Intention::kNone, field);
  EXPECT_FALSE(r.ball_known) << "told as unknown, not as a plausible wrong ball";
  EXPECT_DOUBLE_EQ(r.pose.x_m, 1.3) << "the pose is told as believed";

  teamcomm::TeamMailbox mate(RobotId{TeamColour::kBlue, 2}, teamcomm::MailboxPolicy::from(TeamcommDef{}, field));
  teamcomm::Refusal why = teamcomm::Refusal::kNone;
  EXPECT_TRUE(mate.accept(r, &why)) << teamcomm::refusal_name(why);
  teamcomm::TeamReport unclamped = r;
  unclamped.ball_known = true;
  unclamped.ball_m = belief.ball_m;
  teamcomm::TeamMailbox other(RobotId{TeamColour::kBlue, 3}, teamcomm::MailboxPolicy::from(TeamcommDef{}, field));
  EXPECT_FALSE(other.accept(unclamped)) << "as the belief was, the mailbox refuses it";
}

}  // namespace
}  // namespace legged::robot::team
