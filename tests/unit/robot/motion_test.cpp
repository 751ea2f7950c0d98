// The thin motion stage (motion.h): standing legs, rate-limited head, odometry.
#include "robot/motion/motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged::robot {
namespace {

TEST(RobotMotion, OdometryEqualsCommandedSpeedTimesTheTick) {
  RobotModel model;
  TeamWalkDef walk;
  WalkCommand c;
  c.forward_m_per_step = 0.064;  // 0.1 m/s at 0.64 s per step
  c.left_m_per_step = -0.032;    // -0.05 m/s
  c.turn_ccw_rad_per_step = 0.32;  // 0.5 rad/s
  c.step_period_s = 0.64;
  const MotionOutput out = run_motion(c, JointAngles(), model, walk);
  EXPECT_NEAR(out.odometry.dx_m, 0.1 * 0.04, 1e-12);
  EXPECT_NEAR(out.odometry.dy_m, -0.05 * 0.04, 1e-12);
  EXPECT_NEAR(out.odometry.dheading_rad, 0.5 * 0.04, 1e-12);
}

TEST(RobotMotion, OdometryIsCappedByTheBodySpeedLimits) {
  RobotModel model;
  TeamWalkDef walk;
  WalkCommand c;
  c.forward_m_per_step = 1.0;
  c.left_m_per_step = -1.0;
  c.turn_ccw_rad_per_step = -10.0;
  c.step_period_s = 0.5;
  const MotionOutput out = run_motion(c, JointAngles(), model, walk);
  EXPECT_NEAR(out.odometry.dx_m, model.walk.max_forward_mps * 0.04, 1e-12);
  EXPECT_NEAR(out.odometry.dy_m, -model.walk.max_left_mps * 0.04, 1e-12);
  EXPECT_NEAR(out.odometry.dheading_rad, -model.walk.max_turn_radps * 0.04, 1e-12);
  c.walk_type = WalkType::kHeadOnly;
  EXPECT_DOUBLE_EQ(run_motion(c, JointAngles(), model, walk).odometry.dx_m, 0.0);
}

TEST(RobotMotion, HeadMovesInFiveEqualIncrementsLimitedBySpeed) {
  RobotModel model;
  TeamWalkDef walk;
  JointAngles now;
  now.head_pan_rad = 0.1;
  now.head_tilt_rad = -0.2;
  WalkCommand c;
  c.head_type = HeadType::kAbsolute;
  c.head_pan_rad = 0.15;  // small move: reached within the tick
  c.head_tilt_rad = -1.0; // large move: limited to max_speed x 40 ms
  const MotionOutput out = run_motion(c, now, model, walk);
  const double max_move = model.head.max_speed_radps * 0.04;
  for (int k = 0; k < kFramesPerTick; ++k) {
    const double f = (k + 1) / 5.0;
    EXPECT_NEAR(out.frames[k].head_pan_rad, 0.1 + f * 0.05, 1e-12);
    EXPECT_NEAR(out.frames[k].head_tilt_rad, -0.2 - f * max_move, 1e-12);
    EXPECT_EQ(out.frames[k].leg_rad, kStandingLegRad);
  }
}

TEST(RobotMotion, HeadTargetsAreClampedToTheHeadLimits) {
  RobotModel model;
  TeamWalkDef walk;
  JointAngles now;
  now.head_pan_rad = model.head.pan_max_rad - 0.01;
  now.head_tilt_rad = model.head.tilt_max_rad - 0.01;
  WalkCommand c;
  c.head_pan_rad = 3.0;
  c.head_tilt_rad = 1.0;
  const MotionOutput out = run_motion(c, now, model, walk);
  EXPECT_DOUBLE_EQ(out.frames[4].head_pan_rad, model.head.pan_max_rad);
  EXPECT_DOUBLE_EQ(out.frames[4].head_tilt_rad, model.head.tilt_max_rad);
}

}  // namespace
}  // namespace legged::robot
