// The simple behaviour's choices for hand-built world states.
#include "robot/behaviour/simple_behaviour.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged::robot {
namespace {

constexpr double kBallRadiusM = 0.0425;

struct Fixture {
  RobotId id{TeamColour::kRed, 2};
  TeamWalkDef walk;
  SimpleBehaviourDef simple;
  RobotModel model;
  GameState game;
  Fixture() { game.state = PlayState::kPlaying; }
  SimpleBehaviour behaviour() const { return SimpleBehaviour(id, walk, simple, model, kBallRadiusM); }
};

WorldState world_with(Vec2 ball_rel, Vec2 target_goal_rel, Vec2 own_goal_rel = {-2.0, 0.0}) {
  WorldState w;
  w.ball.known = w.ball.seen_now = true;
  w.ball.age_s = 0.0;
  w.ball.relative_m = ball_rel;
  w.ball.last_sighting.seen = true;
  w.ball.last_sighting.position_m = ball_rel;
  w.ball.last_sighting.bearing_rad = ball_rel.angle_rad();
  w.target_goal.relative_m = target_goal_rel;
  w.own_goal.relative_m = own_goal_rel;
  return w;
}

bool is_zero_walk(const WalkCommand& c) {
  return c.forward_m_per_step == 0.0 && c.left_m_per_step == 0.0 && c.turn_ccw_rad_per_step == 0.0;
}

TEST(RobotSimpleBehaviour, BallAheadWithTargetGoalBehindItPushesForwardAtFullSpeed) {
  Fixture f;
  const BehaviourOutput out = f.behaviour().decide(world_with({0.5, 0.0}, {1.5, 0.05}), f.game, 10);
  EXPECT_EQ(out.skill, Skill::kPush);
  EXPECT_NEAR(out.walk.forward_m_per_step, f.walk.max_forward_m_per_step, 1e-9);
  EXPECT_NEAR(out.walk.left_m_per_step, 0.0, 1e-9);
  EXPECT_NEAR(out.walk.head_pan_rad, 0.0, 1e-9);
  EXPECT_LT(out.walk.head_tilt_rad, 0.0);  // looking down at the ball
  EXPECT_EQ(out.walk.walk_type, f.walk.walk_type);
  EXPECT_DOUBLE_EQ(out.walk.step_period_s, f.walk.step_period_s());
}

TEST(RobotSimpleBehaviour, BallToTheLeftTurnsLeftAndPansLeft) {
  Fixture f;
  const BehaviourOutput out = f.behaviour().decide(world_with({0.3, 0.5}, {1.0, 1.6}), f.game, 10);
  EXPECT_GT(out.walk.turn_ccw_rad_per_step, 0.1);
  EXPECT_GT(out.walk.head_pan_rad, 0.5);
  const BehaviourOutput right = f.behaviour().decide(world_with({0.3, -0.5}, {1.0, -1.6}), f.game, 10);
  EXPECT_LT(right.walk.turn_ccw_rad_per_step, -0.1);
}

TEST(RobotSimpleBehaviour, BallBetweenRobotAndOwnGoalIsNotPushedStraightButWalkedAround) {
  Fixture f;
  // Facing our own goal with the ball in front: the target goal is behind us.
  const WorldState w = world_with({0.5, 0.0}, {-2.0, 0.0}, {1.0, 0.0});
  const BehaviourOutput out = f.behaviour().decide(w, f.game, 10);
  EXPECT_EQ(out.skill, Skill::kApproach);
  // It steps sideways around the ball instead of walking straight through it.
  const double heading = std::atan2(out.walk.left_m_per_step, out.walk.forward_m_per_step);
  EXPECT_GT(std::abs(heading), deg_to_rad(15.0));
  EXPECT_GT(std::abs(out.walk.left_m_per_step), 0.01);
}

TEST(RobotSimpleBehaviour, ApproachHeadsForThePointBehindTheBall) {
  Fixture f;
  // Ball ahead-left, target goal to the right of it: behind-the-ball point is further left.
  const WorldState w = world_with({0.6, 0.3}, {0.8, -1.5});
  const BehaviourOutput out = f.behaviour().decide(w, f.game, 10);
  EXPECT_EQ(out.skill, Skill::kApproach);
  EXPECT_GT(out.walk.left_m_per_step, 0.0);
  EXPECT_GT(out.walk.turn_ccw_rad_per_step, 0.0);  // body turns toward the ball
  const TeamWalkDef& lim = f.walk;
  EXPECT_LE(std::hypot(out.walk.forward_m_per_step / lim.max_forward_m_per_step,
                       out.walk.left_m_per_step / lim.max_left_m_per_step),
            1.0 + 1e-9);
}

TEST(RobotSimpleBehaviour, NotPlayingMeansZeroWalkAndHeadLevel) {
  Fixture f;
  for (PlayState s : {PlayState::kInitial, PlayState::kReady, PlayState::kSet, PlayState::kFinished}) {
    f.game.state = s;
    const BehaviourOutput out = f.behaviour().decide(world_with({0.5, 0.2}, {1.5, 0.0}), f.game, 10);
    EXPECT_EQ(out.skill, Skill::kStand);
    EXPECT_TRUE(is_zero_walk(out.walk));
    EXPECT_DOUBLE_EQ(out.walk.head_tilt_rad, 0.0);
    EXPECT_DOUBLE_EQ(out.walk.head_pan_rad, 0.0);
  }
  f.game.state = PlayState::kPlaying;
  f.game.paused = true;
  EXPECT_TRUE(is_zero_walk(f.behaviour().decide(world_with({0.5, 0.2}, {1.5, 0.0}), f.game, 10).walk));
}

TEST(RobotSimpleBehaviour, PenalizedRobotStandsWhileTeammatesPlay) {
  Fixture f;
  f.game.team(TeamColour::kRed).penalized[1] = true;  // player 2
  const BehaviourOutput out = f.behaviour().decide(world_with({0.5, 0.0}, {1.5, 0.0}), f.game, 10);
  EXPECT_EQ(out.skill, Skill::kStand);
  EXPECT_TRUE(is_zero_walk(out.walk));
  f.id.player = 3;  // player 3 of the same team is not penalized
  EXPECT_EQ(f.behaviour().decide(world_with({0.5, 0.0}, {1.5, 0.0}), f.game, 10).skill, Skill::kPush);
}

TEST(RobotSimpleBehaviour, NoBallTurnsOnTheSpotWhileTheHeadSweeps) {
  Fixture f;
  WorldState w;
  const SimpleBehaviour b = f.behaviour();
  const BehaviourOutput a = b.decide(w, f.game, 0);
  EXPECT_EQ(a.skill, Skill::kSearch);
  EXPECT_DOUBLE_EQ(a.walk.forward_m_per_step, 0.0);
  EXPECT_DOUBLE_EQ(a.walk.left_m_per_step, 0.0);
  EXPECT_NEAR(a.walk.turn_ccw_rad_per_step,
              f.simple.search_turn_fraction * f.walk.max_turn_rad_per_step, 1e-12);
  const BehaviourOutput quarter = b.decide(w, f.game, kSearchSweepTicks / 4);
  const BehaviourOutput three_quarters = b.decide(w, f.game, 3 * kSearchSweepTicks / 4);
  EXPECT_NEAR(quarter.walk.head_pan_rad, 0.0, 0.2);
  EXPECT_LT(a.walk.head_pan_rad, -0.5);
  EXPECT_GT(b.decide(w, f.game, kSearchSweepTicks / 2).walk.head_pan_rad, 0.5);
  EXPECT_NEAR(three_quarters.walk.head_pan_rad, 0.0, 0.2);
  // Deterministic in the tick.
  EXPECT_DOUBLE_EQ(b.decide(w, f.game, 7).walk.head_pan_rad, b.decide(w, f.game, 7 + kSearchSweepTicks).walk.head_pan_rad);
}

TEST(RobotSimpleBehaviour, BallRememberedTooLongIsSearchedForTowardItsLastSide) {
  Fixture f;
  WorldState w = world_with({0.4, -0.4}, {1.5, 0.0});
  w.ball.seen_now = false;
  w.ball.age_s = f.simple.ball_memory_s - 0.1;
  EXPECT_NE(f.behaviour().decide(w, f.game, 3).skill, Skill::kSearch);
  w.ball.age_s = f.simple.ball_memory_s + 0.1;
  const BehaviourOutput out = f.behaviour().decide(w, f.game, 3);
  EXPECT_EQ(out.skill, Skill::kSearch);
  EXPECT_LT(out.walk.turn_ccw_rad_per_step, 0.0);  // last seen on the right
}

TEST(RobotSimpleBehaviour, WalkLimitsKeepForwardAndLeftInsideTheEllipse) {
  TeamWalkDef lim;
  WalkCommand c;
  c.forward_m_per_step = 1.0;
  c.left_m_per_step = 1.0;
  c.turn_ccw_rad_per_step = -5.0;
  const WalkCommand out = clamp_to_walk_limits(c, lim);
  EXPECT_NEAR(std::hypot(out.forward_m_per_step / lim.max_forward_m_per_step,
                         out.left_m_per_step / lim.max_left_m_per_step),
              1.0, 1e-12);
  EXPECT_NEAR(out.left_m_per_step / out.forward_m_per_step, 1.0, 1e-12);  // direction kept
  EXPECT_DOUBLE_EQ(out.turn_ccw_rad_per_step, -lim.max_turn_rad_per_step);
}

}  // namespace
}  // namespace legged::robot
