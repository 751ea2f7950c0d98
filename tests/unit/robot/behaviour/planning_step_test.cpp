// From plan to step: step_toward() in PWalk's terms, the IR step-away and
// the obstacle map as the planner reads it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "behaviour_test_world.h"
#include "robot/behaviour/planning/ir_step_away.h"
#include "robot/behaviour/planning/path_planner.h"
#include "robot/behaviour/planning/path_step.h"
#include "robot/behaviour/planning/world_obstacles.h"

namespace legged::robot::behaviour::planning {
namespace {

using robot::testing::test_context;

PathPlan plan_via(const Vec2& waypoint, bool last_leg) {
  PathPlan p;
  p.waypoint_m = waypoint;
  p.direct = last_leg;
  p.path_m = last_leg ? std::vector<Vec2>{{0, 0}, waypoint} : std::vector<Vec2>{{0, 0}, waypoint, {2, 0}};
  p.goal_m = p.path_m.back();
  return p;
}

TEST(StepToward, ABendAheadIsWalkedAtFullSpeedWithoutTurning) {
  const skills::SkillContext ctx = test_context();
  const WalkCommand c = step_toward({0, 0, 0}, plan_via({1, 0}, false), ctx);
  EXPECT_NEAR(c.forward_m_per_step, ctx.walk.max_forward_m_per_step, 1e-12);
  EXPECT_NEAR(c.left_m_per_step, 0.0, 1e-12);
  EXPECT_NEAR(c.turn_ccw_rad_per_step, 0.0, 1e-12);
  EXPECT_EQ(c.walk_type, ctx.walk.walk_type);
}

TEST(StepToward, ADiagonalStepLiesOnTheEllipseOfMaximaAndTurnsTowardThePoint) {
  const skills::SkillContext ctx = test_context();
  // Pose turned: the waypoint is 45 degrees left of the body.
  const Pose2D pose{0.0, 0.0, -kPi / 4};
  const WalkCommand c = step_toward(pose, plan_via({1, 0}, false), ctx);
  const double e = std::hypot(c.forward_m_per_step / ctx.walk.max_forward_m_per_step,
                              c.left_m_per_step / ctx.walk.max_left_m_per_step);
  EXPECT_NEAR(e, 1.0, 1e-9);
  EXPECT_NEAR(std::atan2(c.left_m_per_step, c.forward_m_per_step), kPi / 4, 1e-9);
  EXPECT_NEAR(c.turn_ccw_rad_per_step, std::min(kPi / 4, ctx.walk.max_turn_rad_per_step), 1e-9);
}

TEST(StepToward, TheLastLegStopsOnThePointAndBigTurnsAreClamped) {
  const skills::SkillContext ctx = test_context();
  const WalkCommand near = step_toward({0, 0, 0}, plan_via({0.03, 0}, true), ctx);
  EXPECT_NEAR(near.forward_m_per_step, 0.03, 1e-12);
  const WalkCommand behind = step_toward({0, 0, 0}, plan_via({-1, 0.001}, false), ctx);
  EXPECT_NEAR(behind.turn_ccw_rad_per_step, ctx.walk.max_turn_rad_per_step, 1e-12);
  // Arrived: no step and no spinning on the spot.
  const WalkCommand there = step_toward({0, 0, 0}, plan_via({0.005, 0.005}, true), ctx);
  EXPECT_EQ(there.forward_m_per_step, 0.0);
  EXPECT_EQ(there.left_m_per_step, 0.0);
  EXPECT_EQ(there.turn_ccw_rad_per_step, 0.0);
}

TEST(StepToward, FacingAGivenHeadingInsteadOfTheWaypoint) {
  const skills::SkillContext ctx = test_context();
  StepTowardOptions o;
  o.face_heading_rad = 0.3;
  const WalkCommand c = step_toward({0, 0, 0.1}, plan_via({0, 1}, false), ctx, o);
  EXPECT_NEAR(c.turn_ccw_rad_per_step, 0.2, 1e-12);
  EXPECT_GT(c.left_m_per_step, 0.0);  // still walking toward the waypoint (to the left of the body)
}

TEST(StepToward, NoPlanOrABadPoseStandsStill) {
  const skills::SkillContext ctx = test_context();
  PathPlan none = plan_via({1, 0}, true);
  none.found = false;
  for (const WalkCommand& c :
       {step_toward({0, 0, 0}, none, ctx),
        step_toward({std::numeric_limits<double>::quiet_NaN(), 0, 0}, plan_via({1, 0}, true), ctx)}) {
    EXPECT_EQ(c.forward_m_per_step, 0.0);
    EXPECT_EQ(c.left_m_per_step, 0.0);
    EXPECT_EQ(c.turn_ccw_rad_per_step, 0.0);
  }
}

// A robot moved exactly as each step commands (translation in the body
// frame, then the turn), re-planning every step round the seed's two
// obstacles: it reaches the destination and never comes within the
// clearance. The steps are the team's full-size ones (9 cm forward).
TEST(StepToward, PlanAndStepEveryTickWalksRoundTheObstaclesToTheGoal) {
  const FieldModel field;
  const skills::SkillContext ctx = test_context();
  const PlannerParams params;
  const std::vector<Vec2> obstacles = {{0.0, 0.05}, {0.85, -0.1}};
  const Vec2 goal{1.15, 0.0};
  Pose2D pose{-1.2, -0.1, 0.3};
  bool arrived = false;
  double closest_m = 1e9;
  for (int step = 0; step < 200 && !arrived; ++step) {
    const PathPlan plan = plan_path(field, pose.position(), goal, obstacles, params);
    ASSERT_TRUE(plan.found) << "step " << step;
    const WalkCommand c = step_toward(pose, plan, ctx);
    pose = pose.moved_by(c.forward_m_per_step, c.left_m_per_step, c.turn_ccw_rad_per_step);
    for (const Vec2& o : obstacles) closest_m = std::min(closest_m, (pose.position() - o).norm());
    arrived = (pose.position() - goal).norm() < 0.02;
  }
  EXPECT_TRUE(arrived);
  EXPECT_GE(closest_m, params.clearance_m - 1e-6);
}

// ------------------------------------------------------------ IR step-away ---

IrStepAwayInputs ir_at(const Pose2D& pose, double range_m, double pan_rad = 0.0) {
  IrStepAwayInputs in;
  in.pose_field = pose;
  in.ir_range_m = range_m;
  in.head_pan_rad = pan_rad;
  return in;
}

TEST(IrStepAway, SomethingCloseStraightAheadStepsAwayFromTheKnownObstacle) {
  const FieldModel field;
  const IrStepAwayParams p;
  IrStepAwayInputs in = ir_at({0, 0, 0}, 0.15);
  in.obstacles_m = {{0.35, 0.05}};  // a little to the left of straight ahead
  const IrStepAway s = decide_ir_step_away(field, in, p);
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.side, -1);
  in.obstacles_m = {{0.35, -0.05}};
  EXPECT_EQ(decide_ir_step_away(field, in, p).side, 1);
}

TEST(IrStepAway, WithoutAKnownObstacleTheWaypointThenTheFieldCentreDecides) {
  const FieldModel field;
  const IrStepAwayParams p;
  IrStepAwayInputs in = ir_at({0, -0.5, 0}, 0.15);
  in.obstacles_m = {{1.2, 0.8}};  // known, but far away: not what the IR sees
  in.waypoint_m = Vec2{0.5, -0.8};
  EXPECT_EQ(decide_ir_step_away(field, in, p).side, -1);
  in.waypoint_m.reset();
  EXPECT_EQ(decide_ir_step_away(field, in, p).side, 1);  // the centre is on the left
}

TEST(IrStepAway, NotWhenFarLookingAsideOrSeeingTheWall) {
  const FieldModel field;
  const IrStepAwayParams p;
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({0, 0, 0}, 0.4), p).active);
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({0, 0, 0}, 1.501), p).active);
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({0, 0, 0}, 0.15, 0.5), p).active);
  // Facing the side wall 0.3 m away (the IR 0.16 m of that): the reading is the wall.
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({0, 0.7, kPi / 2}, 0.15), p).active);
  // The same reading in mid-field is a robot.
  EXPECT_TRUE(decide_ir_step_away(field, ir_at({0, 0.0, kPi / 2}, 0.15), p).active);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({0, 0, 0}, nan), p).active);
  EXPECT_FALSE(decide_ir_step_away(field, ir_at({nan, 0, 0}, 0.15), p).active);
}

TEST(IrStepAway, BorderRangeAlongARay) {
  const FieldModel field;
  EXPECT_NEAR(border_range_m(field, {0, 0}, kPi / 2), 1.0, 1e-12);
  EXPECT_NEAR(border_range_m(field, {0, 0}, 0.0), 1.5, 1e-12);  // the goal mouth counts as its line
  EXPECT_NEAR(border_range_m(field, {0, 0.5}, -kPi / 2), 1.5, 1e-12);
  EXPECT_TRUE(std::isinf(border_range_m(field, {0, 3}, kPi / 2)));
}

TEST(IrStepAway, TheCommandIsASidewaysStepAndTheRobotInputsFormAgrees) {
  const FieldModel field;
  const IrStepAwayParams p;
  const skills::SkillContext ctx = test_context();
  const WalkCommand left = ir_step_away_command({true, 1}, ctx, p);
  EXPECT_NEAR(left.left_m_per_step, ctx.walk.max_left_m_per_step, 1e-12);
  EXPECT_EQ(left.forward_m_per_step, 0.0);
  EXPECT_EQ(left.turn_ccw_rad_per_step, 0.0);
  const WalkCommand idle = ir_step_away_command({}, ctx, p);
  EXPECT_EQ(idle.left_m_per_step, 0.0);

  WorldState world = robot::testing::world_at({0, 0, 0}, {1, 0});
  world.obstacles[0].known = true;
  world.obstacles[0].field_m = {0.35, -0.05};
  RobotInputs in = robot::testing::playing_inputs();
  in.ir_range_m = 0.15;
  const IrStepAway s = decide_ir_step_away(field, in, ctx.head, world, std::nullopt, p);
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.side, 1);
  in.joints.head_pan_rad = 0.5;  // the head looks aside: the IR is not looking where the body goes
  EXPECT_FALSE(decide_ir_step_away(field, in, ctx.head, world, std::nullopt, p).active);
}

TEST(WorldObstacles, OnlyKnownOnesInFieldCoordinates) {
  WorldState world;
  EXPECT_TRUE(known_obstacles_m(world).empty());
  world.obstacles[1].known = true;
  world.obstacles[1].field_m = {0.2, -0.4};
  world.obstacles[0].field_m = {9, 9};  // not known: ignored
  const std::vector<Vec2> o = known_obstacles_m(world);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].x, 0.2);
  world.obstacles[0].known = true;
  world.obstacles[0].field_m = {std::numeric_limits<double>::quiet_NaN(), 0};
  EXPECT_EQ(known_obstacles_m(world).size(), 1u);
}

}  // namespace
}  // namespace legged::robot::behaviour::planning
