// The Forward's and the Goalie's decisions (seed chapter 8) and the ball
// call, on hand-built world states and teammates' reports.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviour_test_world.h"
#include "robot/behaviour/roles/field_regions.h"
#include "robot/behaviour/roles/forward.h"
#include "robot/behaviour/roles/goalie.h"
#include "robot/behaviour/skills/get_behind_ball.h"
#include "robot/behaviour/team/ball_call.h"

namespace legged::robot::roles {
namespace {

using testing::playing_inputs;
using testing::test_context;
using testing::world_at;
using testing::world_without_ball;

const RobotId kForward2{TeamColour::kRed, 2};
const RobotId kGoalie1{TeamColour::kRed, 1};

team::BallCall mine() {
  team::BallCall c;
  c.mine = true;
  c.taker_player = 2;
  return c;
}

teamcomm::TeamReport report(int player, const Pose2D& pose, int64_t tick, bool ball_known = false,
                            Vec2 ball = {}) {
  teamcomm::TeamReport r;
  r.sender = RobotId{TeamColour::kRed, player};
  r.tick = tick;
  r.pose = pose;
  r.ball_known = ball_known;
  r.ball_m = ball;
  r.ball_age_s = 0.0;
  r.role = teamcomm::Role::kForward;
  return r;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// ---------------------------------------------------------------- regions ---

TEST(FieldRegions, ThirdsAndEdgeBandsAsDesignSectionEightReadsFigureEleven) {
  const FieldModel f;
  EXPECT_EQ(field_region({-1.2, 0.0}, f), 1);
  EXPECT_EQ(field_region({-1.2, 0.85}, f), 2);
  EXPECT_EQ(field_region({0.0, -0.85}, f), 3);
  EXPECT_EQ(field_region({0.0, 0.0}, f), 4);
  EXPECT_EQ(field_region({1.2, 0.9}, f), 5);
  EXPECT_EQ(field_region({1.2, 0.1}, f), 6);
}

TEST(FieldRegions, SeedDefensivePositionIsHalfAMetreFromTheLeftWallAMetreUpfield) {
  const Vec2 p = seed_cm_to_team_m(50.0, 100.0, FieldModel{});
  EXPECT_NEAR(p.x, -0.5, 1e-9);
  EXPECT_NEAR(p.y, 0.5, 1e-9);
}

// ---------------------------------------------------------------- forward ---

TEST(Forward, NotPlayingStands) {
  Forward f(kForward2, FieldModel{}, test_context());
  RobotInputs in = playing_inputs();
  in.game.state = PlayState::kSet;
  const BehaviourOutput out = f.decide(world_at({0, 0, 0}, {0.3, 0}), in, mine());
  EXPECT_EQ(out.skill, Skill::kStand);
  EXPECT_EQ(out.walk.forward_m_per_step, 0.0);
}

TEST(Forward, BacksAwayFromATeammateTooCloseUnlessTheBallIsNear) {
  Forward f(kForward2, FieldModel{}, test_context());
  RobotInputs in = playing_inputs();
  // Teammate 0.3 m to the right (gap 0.06 m), ball 0.8 m ahead.
  in.teammates.push_back(report(3, {0.0, -0.3, 0.0}, in.tick - 1));
  const BehaviourOutput out = f.decide(world_at({0, 0, 0}, {0.8, 0.0}), in, mine());
  EXPECT_EQ(out.skill, Skill::kForwardBackup);
  EXPECT_GT(out.walk.left_m_per_step, 0.0);  // away from it: to the left
  Forward g(kForward2, FieldModel{}, test_context());
  const BehaviourOutput near = g.decide(world_at({0, 0, 0}, {0.15, 0.0}), in, mine());
  EXPECT_NE(near.skill, Skill::kForwardBackup);
}

TEST(Forward, ATeammateFarAwayOrAStaleReportCausesNoBackup) {
  Forward f(kForward2, FieldModel{}, test_context());
  RobotInputs in = playing_inputs();
  in.teammates.push_back(report(3, {0.0, -0.6, 0.0}, in.tick - 1));
  in.teammates.push_back(report(1, {0.0, -0.2, 0.0}, in.tick - 200));
  EXPECT_NE(f.decide(world_at({0, 0, 0}, {0.8, 0.0}), in, mine()).skill, Skill::kForwardBackup);
}

TEST(Forward, NoBallScansThenTurnsClockwiseWhenTheTargetGoalIsToTheLeft) {
  Forward f(kForward2, FieldModel{}, test_context());
  // Facing -y: the target goal (+x) is on the left.
  const WorldState w = world_without_ball({0.0, 0.0, -kPi / 2});
  BehaviourOutput out = f.decide(w, playing_inputs(), mine());
  EXPECT_EQ(out.skill, Skill::kForwardFindScan);
  EXPECT_EQ(out.walk.turn_ccw_rad_per_step, 0.0);
  bool turned = false;
  for (int i = 0; i < 200 && !turned; ++i) {
    out = f.decide(w, playing_inputs(101 + i), mine());
    if (out.skill == Skill::kForwardFindTurn) {
      turned = true;
      EXPECT_LT(out.walk.turn_ccw_rad_per_step, 0.0);
    }
  }
  EXPECT_TRUE(turned);
}

TEST(Forward, AfterSixTurnsWithoutTheBallGoesToTheDefensivePosition) {
  Forward f(kForward2, FieldModel{}, test_context());
  const WorldState w = world_without_ball({0.5, -0.5, 0.0});
  int turns = 0;
  Skill last = Skill::kStand, prev = Skill::kStand;
  for (int i = 0; i < 3000; ++i) {
    last = f.decide(w, playing_inputs(100 + i), mine()).skill;
    if (last == Skill::kForwardFindTurn && prev != last) ++turns;
    if (last == Skill::kForwardFindDefence) break;
    prev = last;
  }
  EXPECT_EQ(turns, 6);
  EXPECT_EQ(last, Skill::kForwardFindDefence);
  // The defensive point (-0.5, 0.5) is behind-left of a robot at (0.5, -0.5) facing +x.
  const BehaviourOutput out = f.decide(w, playing_inputs(5000), mine());
  EXPECT_LT(out.walk.forward_m_per_step, 0.0);
  EXPECT_GT(out.walk.left_m_per_step, 0.0);
}

TEST(Forward, ATeammatesFreshBallIsWalkedToWhenItsOwnIsLost) {
  Forward f(kForward2, FieldModel{}, test_context());
  RobotInputs in = playing_inputs();
  in.teammates.push_back(report(3, {1.0, 0.5, 0.0}, in.tick - 1, true, {1.0, 0.0}));
  const BehaviourOutput out = f.decide(world_without_ball({0.0, 0.0, 0.0}), in, mine());
  EXPECT_EQ(out.skill, Skill::kForwardFindShared);
  EXPECT_GT(out.walk.forward_m_per_step, 0.05);
}

TEST(Forward, BallCloseAheadWithTheGoalBehindItIsKicked) {
  Forward f(kForward2, FieldModel{}, test_context());
  const BehaviourOutput out = f.decide(world_at({0.5, 0.0, 0.0}, {0.8, 0.0}), playing_inputs(), mine());
  EXPECT_EQ(out.skill, Skill::kForwardKick) << out.skill_label();
  EXPECT_EQ(out.intention, teamcomm::Intention::kGoingForBall);
}

TEST(Forward, TeamWithoutAKickDribblesABallCloseAndOnTarget) {
  auto ctx = test_context();
  ctx.params.kick_enabled = false;
  Forward f(kForward2, FieldModel{}, ctx);
  const BehaviourOutput out = f.decide(world_at({0.5, 0.0, 0.0}, {0.75, 0.0}), playing_inputs(), mine());
  EXPECT_EQ(out.skill, Skill::kForwardDribble) << out.skill_label();
}

TEST(Forward, BallOffTargetButBehindItInTheMiddleIsBunted) {
  auto ctx = test_context();
  ctx.params.kick_enabled = false;
  Forward f(kForward2, FieldModel{}, ctx);
  // Ball 0.4 m ahead-left, robot in the middle third: no line-up needed.
  const BehaviourOutput out = f.decide(world_at({-0.3, -0.3, 0.6}, {-0.0, -0.1}), playing_inputs(), mine());
  EXPECT_EQ(out.skill, Skill::kForwardBunt);
}

TEST(Forward, RobotInFrontOfTheBallGetsBehindIt) {
  Forward f(kForward2, FieldModel{}, test_context());
  // Facing the own goal with the ball between the robot and it.
  const BehaviourOutput out = f.decide(world_at({0.0, 0.0, kPi}, {-0.4, 0.0}), playing_inputs(), mine());
  EXPECT_EQ(out.skill, Skill::kForwardGetBehind);
  EXPECT_GT(std::abs(out.walk.left_m_per_step), 0.005);
}

TEST(Forward, NearTheWallCirclesOnTheFieldSideOfTheBall) {
  // Ball in region 3 by the left wall; robot ahead of it (toward the target), facing it.
  const FieldModel field;
  const Vec2 ball{0.0, 0.8};
  const Pose2D pose{0.4, 0.8, kPi};
  const WorldState w = world_at(pose, ball);
  ASSERT_EQ(field_region(ball, field), 3);
  const Vec2 wall_body = Vec2{0.0, 1.0}.rotated(-pose.heading_rad);
  const int dir = forward_circle_dir(3, w.ball.relative_m, w.target_goal.relative_m, wall_body, 0.25);
  const auto plan = skills::plan_get_behind_ball(w.ball.relative_m, w.target_goal.relative_m, 0.2, 0.25, dir);
  // The circling point, in the field frame, is on the centre side of the ball.
  EXPECT_LT(pose.to_parent(plan.circling_point_m).y, ball.y);
}

TEST(Forward, WhenATeammateTakesTheBallItSupportsBehindTheBall) {
  Forward f(kForward2, FieldModel{}, test_context());
  team::BallCall theirs;
  theirs.mine = false;
  theirs.taker_player = 3;
  const BehaviourOutput out = f.decide(world_at({0.5, 0.3, 0.0}, {0.6, -0.3}), playing_inputs(), theirs);
  EXPECT_EQ(out.skill, Skill::kForwardSupport);
  EXPECT_EQ(out.intention, teamcomm::Intention::kSupporting);
  EXPECT_LT(out.walk.forward_m_per_step, 0.0);  // the support point is behind the ball, behind this robot
}

// ----------------------------------------------------------------- goalie ---

TEST(Goalie, DefendsOnTheBallGoalLineFortyFiveCentimetresOut) {
  Goalie g(kGoalie1, FieldModel{}, test_context());
  // Goalie at the goal mouth, ball far upfield to the left.
  const Pose2D pose{-1.35, 0.0, 0.0};
  const Vec2 ball{0.5, 1.0};
  const BehaviourOutput out = g.decide(world_at(pose, ball), playing_inputs());
  EXPECT_EQ(out.skill, Skill::kGoalieDefend);
  EXPECT_EQ(out.role, teamcomm::Role::kGoalie);
  const Vec2 goal{-1.5, 0.0};
  const Vec2 spot = goal + (ball - goal) * (0.45 / (ball - goal).norm());
  const Vec2 want = pose.to_relative(spot);
  EXPECT_NEAR(std::atan2(out.walk.left_m_per_step, out.walk.forward_m_per_step), want.angle_rad(), 0.05);
  EXPECT_GT(out.walk.turn_ccw_rad_per_step, 0.0);  // body toward the ball
}

TEST(Goalie, ClearsABallInsideEightyCentimetresAndStopsPastOneTwenty) {
  Goalie g(kGoalie1, FieldModel{}, test_context());
  const Pose2D pose{-1.3, 0.0, 0.0};
  BehaviourOutput out = g.decide(world_at(pose, {-0.85, 0.1}), playing_inputs());
  EXPECT_TRUE(starts_with(out.skill_label(), "goalie.clear.")) << out.skill_label();
  // Between 0.8 and 1.2 m: still clearing (hysteresis).
  out = g.decide(world_at(pose, {-0.45, 0.3}), playing_inputs(101));
  EXPECT_TRUE(starts_with(out.skill_label(), "goalie.clear.")) << out.skill_label();
  out = g.decide(world_at(pose, {0.0, 0.3}), playing_inputs(102));
  EXPECT_EQ(out.skill, Skill::kGoalieDefend);
  Goalie h(kGoalie1, FieldModel{}, test_context());
  EXPECT_EQ(h.decide(world_at(pose, {-0.45, 0.3}), playing_inputs()).skill, Skill::kGoalieDefend);
}

TEST(Goalie, AttackRegionsAreTheTwoWedges) {
  const Vec2 goal{-1.5, 0.0};
  const Vec2 ball{-0.8, 0.0};
  EXPECT_TRUE(in_goalie_attack_region({-1.2, 0.2}, ball, goal));   // behind the ball, toward the own goal line
  EXPECT_FALSE(in_goalie_attack_region({-0.4, 0.0}, ball, goal));  // upfield of the ball
  // Ball in a corner beside the goal: the goal-ward wedge lets the robot
  // between the ball and the goal attack it.
  const Vec2 corner{-1.3, 0.8};
  EXPECT_TRUE(in_goalie_attack_region({-1.35, 0.45}, corner, goal));
  EXPECT_FALSE(in_goalie_attack_region({-1.0, 0.95}, corner, goal));
}

TEST(Goalie, WithoutTheBallRotatesClockwiseOnTheLeftAnticlockwiseOnTheRight) {
  Goalie left(kGoalie1, FieldModel{}, test_context());
  BehaviourOutput out = left.decide(world_without_ball({-1.2, 0.3, 0.0}), playing_inputs());
  EXPECT_EQ(out.skill, Skill::kGoalieFindRotate);
  EXPECT_LT(out.walk.turn_ccw_rad_per_step, 0.0);
  Goalie right(kGoalie1, FieldModel{}, test_context());
  out = right.decide(world_without_ball({-1.2, -0.3, 0.0}), playing_inputs());
  EXPECT_GT(out.walk.turn_ccw_rad_per_step, 0.0);
}

TEST(Goalie, AfterAFullTurnWalksBackwardsToTheGoalFacingUpfield) {
  Goalie g(kGoalie1, FieldModel{}, test_context());
  Pose2D pose{-0.8, 0.3, 0.0};
  BehaviourOutput out;
  for (int i = 0; i < 400; ++i) {
    out = g.decide(world_without_ball(pose), playing_inputs(100 + i));
    if (out.skill != Skill::kGoalieFindRotate) break;
    pose.heading_rad = normalize_angle_rad(pose.heading_rad - 0.05);
  }
  pose.heading_rad = 0.0;
  out = g.decide(world_without_ball(pose), playing_inputs(600));
  EXPECT_EQ(out.skill, Skill::kGoalieFindRetreat);
  EXPECT_LT(out.walk.forward_m_per_step, 0.0);  // backwards
  // At home it oscillates its heading.
  out = g.decide(world_without_ball({-1.25, 0.0, 0.0}), playing_inputs(601));
  EXPECT_EQ(out.skill, Skill::kGoalieFindOscillate);
  EXPECT_NE(out.walk.turn_ccw_rad_per_step, 0.0);
}

// -------------------------------------------------------------- ball call ---

team::OwnEstimate self_at(const Pose2D& pose, const Vec2& ball) {
  team::OwnEstimate s;
  s.id = kForward2;
  s.pose = pose;
  s.ball_known = true;
  s.ball_m = ball;
  s.ball_age_s = 0.0;
  return s;
}

TEST(TeammateReports, FreshMeansATeammateAtMostOneSecondOldAndNotFromTheFuture) {
  const RobotId self{TeamColour::kRed, 2};
  EXPECT_TRUE(team::fresh_teammate_report(report(3, {}, 100), self, 100));
  EXPECT_TRUE(team::fresh_teammate_report(report(1, {}, 100 - team::kReportStaleTicks), self, 100));
  EXPECT_FALSE(team::fresh_teammate_report(report(1, {}, 99 - team::kReportStaleTicks), self, 100));  // stale
  EXPECT_FALSE(team::fresh_teammate_report(report(3, {}, 101), self, 100));                            // future
  EXPECT_FALSE(team::fresh_teammate_report(report(2, {}, 100), self, 100));                            // itself
  teamcomm::TeamReport other = report(3, {}, 100);
  other.sender.team = TeamColour::kBlue;
  EXPECT_FALSE(team::fresh_teammate_report(other, self, 100));  // the other team
}

TEST(BallCall, TheTeammateNearerTheBallTakesItAndTiesGoToTheLowerNumber) {
  const TeamWalkDef walk;
  const BehaviourDef params;
  const Vec2 ball{0.5, 0.0};
  std::vector<teamcomm::TeamReport> mates{report(3, {0.3, 0.0, 0.0}, 99, true, ball)};
  team::BallCall c = team::call_ball(self_at({-0.5, 0.0, 0.0}, ball), 100, mates, false, walk, params);
  EXPECT_FALSE(c.mine);
  EXPECT_EQ(c.taker_player, 3);
  // Same place: player 2 wins the tie.
  mates[0].pose = {-0.5, 0.0, 0.0};
  c = team::call_ball(self_at({-0.5, 0.0, 0.0}, ball), 100, mates, false, walk, params);
  EXPECT_TRUE(c.mine);
}

TEST(BallCall, StaleReportsGoaliesAndHysteresisAreHonoured) {
  const TeamWalkDef walk;
  const BehaviourDef params;
  const Vec2 ball{0.5, 0.0};
  const team::OwnEstimate self = self_at({-0.5, 0.0, 0.0}, ball);
  std::vector<teamcomm::TeamReport> stale{report(3, {0.3, 0.0, 0.0}, 100 - team::kReportStaleTicks - 1, true, ball)};
  EXPECT_TRUE(team::call_ball(self, 100, stale, false, walk, params).mine);
  std::vector<teamcomm::TeamReport> goalie{report(1, {0.3, 0.0, 0.0}, 99, true, ball)};
  goalie[0].role = teamcomm::Role::kGoalie;
  EXPECT_TRUE(team::call_ball(self, 100, goalie, false, walk, params).mine);
  // Slightly nearer teammate: this robot keeps the ball it was taking.
  std::vector<teamcomm::TeamReport> near{report(3, {-0.45, 0.0, 0.0}, 99, true, ball)};
  EXPECT_FALSE(team::call_ball(self, 100, near, false, walk, params).mine);
  EXPECT_TRUE(team::call_ball(self, 100, near, true, walk, params).mine);
}

TEST(BallCall, WithoutItsOwnBallARobotLeavesTheBallToATeammateThatSeesIt) {
  team::OwnEstimate self = self_at({0.0, 0.0, 0.0}, {});
  self.ball_known = false;
  std::vector<teamcomm::TeamReport> mates{report(3, {1.0, 0.0, 0.0}, 99, true, {1.3, 0.0})};
  EXPECT_FALSE(team::call_ball(self, 100, mates, false, TeamWalkDef{}, BehaviourDef{}).mine);
}

}  // namespace
}  // namespace legged::robot::roles
