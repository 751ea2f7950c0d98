// The Forward's penalty fence (roles/penalty_fence.h): who holds the own
// penalty region, and the walk cut so the robot stays out of it.
#include <gtest/gtest.h>

#include "behaviour_test_world.h"
#include "robot/behaviour/roles/forward.h"
#include "robot/behaviour/roles/penalty_fence.h"

namespace legged::robot::roles {
namespace {

using testing::playing_inputs;
using testing::test_context;
using testing::world_at;

const RobotId kForward2{TeamColour::kRed, 2};

teamcomm::TeamReport report_of(int player, teamcomm::Role role, const Pose2D& pose, int64_t tick) {
  teamcomm::TeamReport r;
  r.sender = RobotId{TeamColour::kRed, player};
  r.tick = tick;
  r.pose = pose;
  r.role = role;
  return r;
}

// The test field: 3 m x 2 m, penalty region 0.65 m deep and 1 m wide, so
// the own region (red attacks yellow: own goal at x = -1.5) is
// x in [-1.5, -0.85], |y| <= 0.5.
WalkCommand step(double forward_m, double left_m) {
  WalkCommand c = test_context().base_command();
  c.forward_m_per_step = forward_m;
  c.left_m_per_step = left_m;
  return c;
}

TEST(PenaltyFence, AFreshReportOfTheGoalieOrOfATeammateInTheRegionHoldsIt) {
  const FieldModel field;
  RobotInputs in = playing_inputs();
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "no reports: teamcomm off";

  in.teammates = {report_of(3, teamcomm::Role::kForward, {0.0, 0.0, 0.0}, in.tick - 1)};
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "a Forward at the centre";

  in.teammates = {report_of(3, teamcomm::Role::kForward, {-1.2, 0.1, 0.0}, in.tick - 1)};
  EXPECT_TRUE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "a Forward in the region";
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, false))
      << "attacking blue, x = -1.2 is in front of the goal it attacks";

  in.teammates = {report_of(1, teamcomm::Role::kGoalie, {-0.2, 0.0, 0.0}, in.tick - 1)};
  EXPECT_TRUE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "the Goalie, even out clearing";
}

TEST(PenaltyFence, StalePenalisedOrOwnReportsDoNotHoldIt) {
  const FieldModel field;
  RobotInputs in = playing_inputs();
  in.teammates = {report_of(1, teamcomm::Role::kGoalie, {-1.2, 0.0, 0.0}, in.tick - team::kReportStaleTicks - 1)};
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "stale";

  in.teammates = {report_of(1, teamcomm::Role::kGoalie, {-1.2, 0.0, 0.0}, in.tick - 1)};
  in.game.team(TeamColour::kRed).penalized[0] = true;
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "penalised goalie is off the field";

  in.game.team(TeamColour::kRed).penalized[0] = false;
  in.teammates = {report_of(2, teamcomm::Role::kGoalie, {-1.2, 0.0, 0.0}, in.tick - 1)};
  EXPECT_FALSE(teammate_holds_own_penalty_region(kForward2, in, field, true)) << "its own id";
}

TEST(PenaltyFence, BoxIsTheRegionGrownOnItsOpenSides) {
  const FenceBox box = own_penalty_fence_box(FieldModel{}, 0.15);
  EXPECT_NEAR(box.max_x_m, -0.70, 1e-9);
  EXPECT_NEAR(box.half_y_m, 0.65, 1e-9);
  EXPECT_TRUE(box.contains({-0.75, 0.6}));
  EXPECT_FALSE(box.contains({-0.65, 0.0}));
  EXPECT_FALSE(box.contains({-1.2, 0.7}));
}

TEST(PenaltyFence, FarFromTheBoxOrWalkingAwayTheWalkIsUnchanged) {
  const skills::SkillContext ctx = test_context();
  const FenceBox box = own_penalty_fence_box(FieldModel{}, 0.15);
  // At the centre facing the own goal, a full step toward it: far away.
  const WalkCommand far = fence_walk({0.0, 0.0, kPi}, box, step(0.1, 0.0), ctx);
  EXPECT_DOUBLE_EQ(far.forward_m_per_step, 0.1);
  // Just outside the upfield edge, facing upfield, walking upfield.
  const WalkCommand away = fence_walk({-0.65, 0.0, 0.0}, box, step(0.1, 0.02), ctx);
  EXPECT_DOUBLE_EQ(away.forward_m_per_step, 0.1);
  EXPECT_DOUBLE_EQ(away.left_m_per_step, 0.02);
}

TEST(PenaltyFence, NearTheBoxTheStepTowardItEndsOnItsEdge) {
  const skills::SkillContext ctx = test_context();
  const FenceBox box = own_penalty_fence_box(FieldModel{}, 0.15);
  // 0.04 m upfield of the edge, facing the own goal (-x), a 0.1 m step
  // forward and 0.03 m to the left (team -y): only 0.04 m of it toward x.
  const Pose2D pose{-0.66, 0.0, kPi};
  const WalkCommand cut = fence_walk(pose, box, step(0.1, 0.03), ctx);
  const Vec2 team = Vec2{cut.forward_m_per_step, cut.left_m_per_step}.rotated(pose.heading_rad);
  EXPECT_NEAR(team.x, -0.04, 1e-9) << "the step ends on the edge";
  EXPECT_NEAR(team.y, -0.03, 1e-9) << "the sideways part is kept";
}

TEST(PenaltyFence, InsideTheBoxTheRobotWalksOutThroughTheNearerOpenSide) {
  const skills::SkillContext ctx = test_context();
  const FenceBox box = own_penalty_fence_box(FieldModel{}, 0.15);
  // Near the upfield edge: out upfield (+x) whatever it wanted.
  const Pose2D front{-0.8, 0.1, kPi / 2};
  const WalkCommand a = fence_walk(front, box, step(-0.1, 0.0), ctx);
  const Vec2 a_team = Vec2{a.forward_m_per_step, a.left_m_per_step}.rotated(front.heading_rad);
  EXPECT_NEAR(a_team.x, ctx.walk.max_left_m_per_step, 1e-9) << "facing +y, so out is a full sidestep";
  EXPECT_NEAR(a_team.y, 0.0, 1e-9);
  // Near the -y side, deep in the region: out toward -y.
  const Pose2D side{-1.3, -0.6, 0.0};
  const WalkCommand b = fence_walk(side, box, step(0.1, 0.0), ctx);
  const Vec2 b_team = Vec2{b.forward_m_per_step, b.left_m_per_step}.rotated(side.heading_rad);
  EXPECT_LT(b_team.y, -0.02);
  EXPECT_NEAR(b_team.x, 0.0, 1e-9);
}

TEST(PenaltyFence, TheForwardChasingABallIntoItsOwnRegionStopsAtTheFenceWhileTheGoalieReports) {
  Forward f(kForward2, FieldModel{}, test_context());
  RobotInputs in = playing_inputs();
  // Facing the own goal just outside the fence, the ball in the region ahead.
  const WorldState w = world_at({-0.66, 0.0, kPi}, {-1.1, 0.0});
  const BehaviourOutput free_run = f.decide(w, in, team::BallCall{});
  EXPECT_FALSE(free_run.fenced) << "no reports: the seed's Forward";

  in.teammates = {report_of(1, teamcomm::Role::kGoalie, {-1.3, 0.0, 0.0}, in.tick - 1)};
  Forward g(kForward2, FieldModel{}, test_context());
  const BehaviourOutput fenced = g.decide(w, in, team::BallCall{});
  EXPECT_TRUE(fenced.fenced) << fenced.skill_label();
  EXPECT_NE(fenced.skill_label().find("+fenced"), std::string::npos) << fenced.skill_label();
  const Vec2 team = Vec2{fenced.walk.forward_m_per_step, fenced.walk.left_m_per_step}.rotated(kPi);
  EXPECT_GE(team.x, -0.04 - 1e-9) << "no further toward the own goal than the fence";
}

}  // namespace
}  // namespace legged::robot::roles
