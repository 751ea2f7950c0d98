// The shared skills (seed chapter 7) on hand-built world states.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviour_test_world.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/dribble_ball.h"
#include "robot/behaviour/skills/get_behind_ball.h"
#include "robot/behaviour/skills/kick_ball.h"
#include "robot/behaviour/skills/scan_for_ball.h"
#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::skills {
namespace {

using testing::test_context;
using testing::world_at;

// ------------------------------------------------------------- TrackBall ---

TEST(TrackBall, BallAheadOnTheGroundIsCentredWithTheHeadLookingDown) {
  const SkillContext ctx = test_context();
  const HeadTarget t = head_angles_for({0.6, 0.0}, ctx.ball_radius_m, ctx.head);
  EXPECT_NEAR(t.pan_rad, 0.0, 1e-9);
  // Neck 0.12 m up, ball centre 0.0425 m, 0.5 m ahead of the neck.
  EXPECT_NEAR(t.tilt_rad, std::atan2(ctx.ball_radius_m - ctx.head.neck_height_m, 0.5), 1e-9);
}

TEST(TrackBall, BallToTheLeftPansLeftAndABallUnderTheChinIsClippedToTheHeadRange) {
  const SkillContext ctx = test_context();
  EXPECT_GT(head_angles_for({0.5, 0.4}, ctx.ball_radius_m, ctx.head).pan_rad, 0.6);
  const HeadTarget under = head_angles_for({0.05, 0.0}, ctx.ball_radius_m, ctx.head);
  EXPECT_GE(under.tilt_rad, ctx.head.tilt_min_rad);
  EXPECT_LT(under.tilt_rad, -1.0);  // B.x clipped to 4 cm: steeply down, not beyond the limit
}

TEST(TrackBall, FarFromTheImageCentreMovesAbsolutelyNearItMovesRelativelyAndGently) {
  const SkillContext ctx = test_context();
  const Vec2 ball{0.5, 0.3};
  const HeadTarget aim = head_angles_for(ball, ctx.ball_radius_m, ctx.head);
  const HeadTarget far = track_ball(ball, ctx.ball_radius_m, ctx.head, 0.0, 0.0);
  EXPECT_EQ(far.head_type, HeadType::kAbsolute);
  EXPECT_NEAR(far.pan_rad, aim.pan_rad, 1e-9);
  const HeadTarget near = track_ball(ball, ctx.ball_radius_m, ctx.head, aim.tilt_rad + 0.05, aim.pan_rad - 0.1);
  EXPECT_EQ(near.head_type, HeadType::kRelative);
  EXPECT_NEAR(near.pan_rad, kSmoothGain * 0.1, 1e-9);
  EXPECT_NEAR(near.tilt_rad, -kSmoothGain * 0.05, 1e-9);
}

// ----------------------------------------------------------- ScanForBall ---

// Pan change along the lower edge of a lap.
double lower_scan_pan_direction(bool clockwise) {
  ScanForBall scan;
  const ScanRect rect;
  scan.start(clockwise, rect);
  double last_pan = 0.0, sum = 0.0;
  bool was_low = false;
  for (int i = 0; i < 200 && scan.laps() == 0; ++i) {
    const HeadTarget t = scan.step();
    const bool low = std::abs(t.tilt_rad - rect.tilt_lower_rad) < 1e-9;
    if (low && was_low) sum += t.pan_rad - last_pan;
    was_low = low;
    last_pan = t.pan_rad;
  }
  return sum;
}

TEST(ScanForBall, ClockwiseSweepsTheLowerScanLeftwardAnticlockwiseRightward) {
  EXPECT_GT(lower_scan_pan_direction(true), 1.0);   // pan increases: leftward
  EXPECT_LT(lower_scan_pan_direction(false), -1.0);
}

TEST(ScanForBall, StaysOnTheRectangleAndCountsLaps) {
  ScanForBall scan;
  const ScanRect rect;
  scan.start(true, rect);
  for (int i = 0; i < 400; ++i) {
    const HeadTarget t = scan.step();
    const bool on_pan_edge = std::abs(t.pan_rad - rect.pan_left_rad) < 1e-9 || std::abs(t.pan_rad - rect.pan_right_rad) < 1e-9;
    const bool on_tilt_edge =
        std::abs(t.tilt_rad - rect.tilt_upper_rad) < 1e-9 || std::abs(t.tilt_rad - rect.tilt_lower_rad) < 1e-9;
    ASSERT_TRUE(on_pan_edge || on_tilt_edge) << i;
  }
  const double perimeter = 2.0 * ((rect.pan_left_rad - rect.pan_right_rad) + (rect.tilt_upper_rad - rect.tilt_lower_rad));
  EXPECT_EQ(scan.laps(), static_cast<int>(400 * rect.speed_rad_per_tick / perimeter));
}

// --------------------------------------------------------- GetBehindBall ---

TEST(GetBehindBall, RobotBehindTheBallGoesStraightToTheTargetPoint) {
  const SkillContext ctx = test_context();
  const GetBehindBallPlan p = plan_get_behind_ball({0.6, 0.0}, {2.0, 0.0}, 0.2, 0.25, +1);
  EXPECT_TRUE(p.to_target);
  EXPECT_NEAR(p.target_point_m.x, 0.4, 1e-9);
  const WalkCommand c = get_behind_ball({0.6, 0.0}, {2.0, 0.0}, 0.2, 0.25, +1, ctx);
  EXPECT_GT(c.forward_m_per_step, 0.05);
  EXPECT_NEAR(c.left_m_per_step, 0.0, 1e-9);
  EXPECT_NEAR(c.turn_ccw_rad_per_step, 0.0, 1e-9);
}

TEST(GetBehindBall, RobotOnTheWrongSideCirclesRoundTheBallInTheChosenDirection) {
  const SkillContext ctx = test_context();
  // Ball ahead, the aim behind the robot: the target point is beyond the ball.
  const GetBehindBallPlan ccw = plan_get_behind_ball({0.4, 0.0}, {-2.0, 0.0}, 0.2, 0.25, +1);
  EXPECT_FALSE(ccw.to_target);
  const WalkCommand left = get_behind_ball({0.4, 0.0}, {-2.0, 0.0}, 0.2, 0.25, +1, ctx);
  const WalkCommand right = get_behind_ball({0.4, 0.0}, {-2.0, 0.0}, 0.2, 0.25, -1, ctx);
  // Going round counter-clockwise (seen from above) from in front of the
  // ball means passing it on the robot's right.
  EXPECT_LT(left.left_m_per_step, -0.005);
  EXPECT_GT(right.left_m_per_step, 0.005);
}

TEST(GetBehindBall, ShortestDirectionFollowsTheSideOfTheAimBallLine) {
  // Aim along +x from a ball at (0.4, 0): a robot on the left of that line
  // (seen from the ball looking at the aim) goes counter-clockwise.
  EXPECT_EQ(shortest_circle_dir({0.4, -0.3}, {2.0, -0.3}), +1);  // robot at +0.3 y of the line
  EXPECT_EQ(shortest_circle_dir({0.4, 0.3}, {2.0, 0.3}), -1);
}

// --------------------------------------------------------------- BuntBall ---

TEST(BuntBall, TargetToTheRightInducesALeftwardComponent) {
  const SkillContext ctx = test_context();
  const WalkCommand c = bunt_ball({0.5, 0.0}, Vec2::from_polar(1.5, deg_to_rad(-45.0)), SkillSensors{}, ctx);
  EXPECT_NEAR(c.forward_m_per_step, ctx.walk.max_forward_m_per_step, 0.02);
  EXPECT_GT(c.left_m_per_step, 0.0);
  const WalkCommand straight = bunt_ball({0.5, 0.0}, {2.0, 0.0}, SkillSensors{}, ctx);
  EXPECT_NEAR(straight.left_m_per_step, 0.0, 1e-9);
}

// --------------------------------------------------------------- KickBall ---

TEST(KickBall, ApproachesAtEightyPercentWithTheHeadHeldToClearTheBall) {
  const SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  const WorldState w = world_at({0.0, 0.0, 0.0}, {0.6, 0.02});
  const WalkCommand c = kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kApproach);
  EXPECT_NEAR(c.forward_m_per_step, 0.8 * ctx.walk.max_forward_m_per_step, 1e-3);
  // Close to the chest it slows down to trap the ball.
  const WorldState close = world_at({0.0, 0.0, 0.0}, {0.2, 0.0});
  const WalkCommand slow = kick.step(close, SkillSensors{}, close.target_goal.relative_m, ctx);
  EXPECT_LT(slow.forward_m_per_step, 0.5 * ctx.walk.max_forward_m_per_step);
  EXPECT_GE(slow.forward_m_per_step, kFinalSpeedFraction * ctx.walk.max_forward_m_per_step - 1e-9);
  EXPECT_DOUBLE_EQ(c.head_tilt_rad, kClearTiltRad);
  EXPECT_GT(c.turn_ccw_rad_per_step, 0.0);
}

TEST(KickBall, ABallOutsideFifteenDegreesAbortsTheApproach) {
  const SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  const WorldState w = world_at({0.0, 0.0, 0.0}, Vec2::from_polar(0.35, deg_to_rad(25.0)));
  kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kAborted);
}

TEST(KickBall, LosingSightTrapsFeelsTheBallAndKicksWithWalkTypeTwo) {
  const SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  WorldState w = world_at({0.0, 0.0, 0.0}, {0.3, 0.0});
  kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  // The ball goes under the head: unseen, remembered at the chest.
  w = world_at({0.0, 0.0, 0.0}, {0.17, 0.0}, /*ball_seen=*/false);
  SkillSensors felt;
  felt.mouth_load = 0.8;
  WalkCommand c = kick.step(w, felt, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kTrap);
  EXPECT_EQ(c.walk_type, kLowStanceWalkType);
  EXPECT_DOUBLE_EQ(c.head_tilt_rad, ctx.head.tilt_min_rad);
  int kick_ticks = 0;
  for (int i = 0; i < 100 && kick.running(); ++i) {
    c = kick.step(w, felt, w.target_goal.relative_m, ctx);
    if (c.walk_type == WalkType::kKick) ++kick_ticks;
  }
  EXPECT_EQ(kick.phase(), KickPhase::kDone);
  EXPECT_GE(kick_ticks, kKickTicks - 1);
}

TEST(KickBall, AlignTakesAtMostTheConfiguredRotationalSteps) {
  SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  // The goal far to the left: aligning would take many steps.
  WorldState w = world_at({0.0, 0.0, -1.2}, Vec2{0.3, 0.0}.rotated(-1.2));
  kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  w.ball.seen_now = false;
  SkillSensors felt;
  felt.mouth_load = 0.8;
  int turning_ticks = 0;
  for (int i = 0; i < 200 && kick.running(); ++i) {
    const WalkCommand c = kick.step(w, felt, w.target_goal.relative_m, ctx);
    if (kick.phase() == KickPhase::kAlign && c.turn_ccw_rad_per_step > 0.0) ++turning_ticks;
  }
  EXPECT_EQ(kick.phase(), KickPhase::kDone);
  EXPECT_LE(turning_ticks, ctx.params.kick_align_steps * ctx.ticks_per_step() + 1);
  EXPECT_GE(turning_ticks, ctx.params.kick_align_steps * ctx.ticks_per_step() - 1);
}

TEST(KickBall, NothingInTheMouthAbortsTheKick) {
  const SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  WorldState w = world_at({0.0, 0.0, 0.0}, {0.3, 0.0});
  kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  w.ball.seen_now = false;
  for (int i = 0; i < 50 && kick.running(); ++i) kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kAborted);
}

TEST(KickBall, TheBallSeenAgainWhileTrappedAbortsTheKick) {
  const SkillContext ctx = test_context();
  KickBall kick;
  kick.start();
  WorldState w = world_at({0.0, 0.0, 0.0}, {0.3, 0.0});
  kick.step(w, SkillSensors{}, w.target_goal.relative_m, ctx);
  w.ball.seen_now = false;
  SkillSensors felt;
  felt.mouth_load = 0.8;
  kick.step(w, felt, w.target_goal.relative_m, ctx);
  ASSERT_EQ(kick.phase(), KickPhase::kTrap);
  w.ball.seen_now = true;
  // Seen while the head is still on its way down: no abort.
  felt.head_tilt_rad = -0.6;
  kick.step(w, felt, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kTrap);
  felt.head_tilt_rad = ctx.head.tilt_min_rad;
  kick.step(w, felt, w.target_goal.relative_m, ctx);
  EXPECT_EQ(kick.phase(), KickPhase::kAborted);
}

TEST(KickBall, CanKickNeedsTheBallCloseAheadAndTheGoalBehindIt) {
  const SkillContext ctx = test_context();
  const WorldState ok = world_at({0.0, 0.0, 0.0}, {0.3, 0.0});
  EXPECT_TRUE(can_kick(ok, ok.target_goal.relative_m, ctx));
  const WorldState far = world_at({0.0, 0.0, 0.0}, {1.0, 0.0});
  EXPECT_FALSE(can_kick(far, far.target_goal.relative_m, ctx));
  const WorldState wrong_way = world_at({0.0, 0.0, kPi}, {-0.3, 0.0});  // facing the own goal
  EXPECT_FALSE(can_kick(wrong_way, wrong_way.target_goal.relative_m, ctx));
}

// ------------------------------------------------------------ DribbleBall ---

TEST(DribbleBall, WalksOnBlindAfterLosingSightAndKnocksExtendTheCounter) {
  const SkillContext ctx = test_context();
  auto blind_ticks = [&ctx](bool knock) {
    DribbleBall d;
    d.start();
    WorldState w = world_at({0.0, 0.0, 0.0}, {0.25, 0.0});
    WalkCommand c = d.step(w, SkillSensors{}, ctx);
    EXPECT_DOUBLE_EQ(c.mouth_rad, kDribbleMouthRad);
    w.ball.seen_now = false;
    int ticks = 0;
    for (int i = 0; i < 200 && d.phase() != DribblePhase::kBackUp && d.running(); ++i) {
      SkillSensors s;
      s.mouth_load = knock && i == 3 ? 0.5 : 0.0;
      c = d.step(w, s, ctx);
      if (d.phase() == DribblePhase::kBlind) {
        EXPECT_GT(c.forward_m_per_step, 0.0);
        ++ticks;
      }
    }
    EXPECT_EQ(d.phase(), DribblePhase::kBackUp);
    return ticks;
  };
  const int plain = blind_ticks(false);
  EXPECT_NEAR(plain, ctx.params.dribble_blind_ticks, 1);
  EXPECT_EQ(blind_ticks(true), plain + ctx.params.dribble_knock_ticks);
}

TEST(DribbleBall, BacksUpWhenTheBallIsStillUnseenAndEndsWhenItIsSeen) {
  const SkillContext ctx = test_context();
  DribbleBall d;
  d.start();
  WorldState w = world_at({0.0, 0.0, 0.0}, {0.25, 0.0});
  d.step(w, SkillSensors{}, ctx);
  w.ball.seen_now = false;
  WalkCommand c;
  for (int i = 0; i < 100 && d.phase() != DribblePhase::kBackUp; ++i) c = d.step(w, SkillSensors{}, ctx);
  c = d.step(w, SkillSensors{}, ctx);
  EXPECT_EQ(d.phase(), DribblePhase::kBackUp);
  EXPECT_LT(c.forward_m_per_step, 0.0);
  w.ball.seen_now = true;
  d.step(w, SkillSensors{}, ctx);
  EXPECT_EQ(d.phase(), DribblePhase::kDone);
}

}  // namespace
}  // namespace legged::robot::skills
