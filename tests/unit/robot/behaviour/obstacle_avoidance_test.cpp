// The obstacles challenge's post-processing of the striker's skills
// (robot/behaviour/challenge/obstacle_avoidance.h) on hand-built world
// states: which skills the planner guides, the planner's circle, and the IR
// step-away overriding everything.
#include "robot/behaviour/challenge/obstacle_avoidance.h"

#include <gtest/gtest.h>

#include <string>

#include "behaviour_test_world.h"

namespace legged::robot::challenge {
namespace {

using robot::testing::playing_inputs;
using robot::testing::test_context;
using robot::testing::world_at;

// The striker at the origin facing +x, the ball 1.2 m ahead, lined up with
// the goal straight beyond it; obstacles as given (known, field frame).
struct Scene {
  FieldModel field;
  skills::SkillContext ctx = test_context();
  WorldState world;
  RobotInputs in = playing_inputs();
  SkillInputs si;

  explicit Scene(std::vector<Vec2> obstacles, Pose2D pose = {-0.6, 0.0, 0.0}, Vec2 ball = {0.6, 0.0}) {
    world = world_at(pose, ball);
    for (size_t i = 0; i < obstacles.size() && i < world.obstacles.size(); ++i) {
      world.obstacles[i].known = true;
      world.obstacles[i].field_m = obstacles[i];
      world.obstacles[i].relative_m = pose.to_relative(obstacles[i]);
      world.obstacles[i].observations = 20;
    }
    in.ir_range_m = 1.501;
    si.world = &world;
    si.line_up_m = world.target_goal.relative_m;
    si.defence_m = pose.to_relative({0.75, 0.0});
    si.ctx = &ctx;
    si.field = &field;
  }

  // The skill's own output: straight ahead at full speed.
  BehaviourOutput run(ChallengeSkill skill) {
    BehaviourOutput out;
    out.walk = ctx.base_command();
    out.walk.forward_m_per_step = ctx.walk.max_forward_m_per_step;
    out.walk.head_tilt_rad = -0.3;
    out.skill = Skill::kChallenge;
    out.skill_step = challenge_skill_name(skill);
    avoid_obstacles(skill, world, in, si, field, ctx, &out);
    return out;
  }
};

TEST(ObstacleAvoidance, WithoutKnownObstaclesTheSkillsOutputStands) {
  Scene s({});
  const BehaviourOutput out = s.run(ChallengeSkill::kGoBehind);
  EXPECT_EQ(out.skill_label(), "challenge.gobehind");
  EXPECT_EQ(out.walk.forward_m_per_step, s.ctx.walk.max_forward_m_per_step);
  EXPECT_EQ(out.walk.left_m_per_step, 0.0);
}

TEST(ObstacleAvoidance, GoBehindFollowsThePlannerRoundAnObstacleOnTheWayAndKeepsTheHead) {
  Scene s({{0.0, 0.05}});  // on the line to the ball, a little left of it
  const BehaviourOutput out = s.run(ChallengeSkill::kGoBehind);
  EXPECT_EQ(out.skill_label(), "challenge.gobehind.planned");
  EXPECT_LT(out.walk.left_m_per_step, 0.0) << "the shorter way round is to the right";
  EXPECT_EQ(out.walk.head_tilt_rad, -0.3);
}

TEST(ObstacleAvoidance, TheCircleIsTheBiggestThatLeavesTheDestinationRoom) {
  EXPECT_EQ(obstacle_clearance_m({0.4, 0.0}, {}), kMaxObstacleClearanceM);
  EXPECT_EQ(obstacle_clearance_m({0.4, 0.0}, {{-0.6, 0.0}, {0.4, 0.9}}), kMaxObstacleClearanceM);
  // The ball beside an obstacle: the circle shrinks to leave the destination kDestinationRoomM outside it...
  EXPECT_NEAR(obstacle_clearance_m({0.4, 0.0}, {{-0.6, 0.0}, {0.4, 0.5}}), 0.5 - kDestinationRoomM, 1e-12);
  // ...but never below the smallest.
  EXPECT_EQ(obstacle_clearance_m({0.4, 0.0}, {{0.4, 0.1}}), kMinObstacleClearanceM);
}

TEST(ObstacleAvoidance, ThePathIsPlannedOnlyWhenTheStraightOneCrossesTheCircle) {
  // Far from the destination (the point behind the ball, about x = 0.4): the biggest circle.
  Scene outside({{-0.2, kMaxObstacleClearanceM + 0.01}});
  EXPECT_EQ(outside.run(ChallengeSkill::kGoBehind).skill_label(), "challenge.gobehind");
  Scene inside({{-0.2, kMaxObstacleClearanceM - 0.01}});
  EXPECT_EQ(inside.run(ChallengeSkill::kGoBehind).skill_label(), "challenge.gobehind.planned");
}

TEST(ObstacleAvoidance, CloseRangeSkillsAreNotPlanned) {
  for (const ChallengeSkill skill : {ChallengeSkill::kAlign, ChallengeSkill::kReachOut, ChallengeSkill::kTouchChest,
                                     ChallengeSkill::kChinWalk, ChallengeSkill::kShoot}) {
    Scene s({{0.0, 0.05}});
    EXPECT_EQ(s.run(skill).skill_label(), std::string("challenge.") + challenge_skill_name(skill));
  }
}

TEST(ObstacleAvoidance, TheIrStepAwayOverridesAnySkill) {
  // A robot 15 cm ahead of the snout, the known obstacle ahead-left: step right.
  for (const ChallengeSkill skill : {ChallengeSkill::kGoBehind, ChallengeSkill::kChinWalk}) {
    Scene s({{-0.35, 0.05}});
    s.in.ir_range_m = 0.15;
    const BehaviourOutput out = s.run(skill);
    EXPECT_EQ(out.skill, Skill::kChallengeIrStepAway);
    EXPECT_NEAR(out.walk.left_m_per_step, -s.ctx.walk.max_left_m_per_step, 1e-9);
    EXPECT_EQ(out.walk.forward_m_per_step, 0.0);
    EXPECT_EQ(out.walk.head_tilt_rad, -0.3);
  }
}

}  // namespace
}  // namespace legged::robot::challenge
