// The PWalk motion stage: WalkCommand -> ParaWalkParams, frames and
// odometry from PWalk, and the brain running on it.
#include "robot/motion/pwalk_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/geometry.h"

namespace legged::robot {
namespace {

TEST(PWalkMotion, CommandBecomesTheSeedsUnitsWithTheTeamsPg) {
  TeamWalkDef team;
  team.walk_type = WalkType::kFastTrot;
  team.pg = 65;
  WalkCommand c;
  c.walk_type = WalkType::kFastTrot;
  c.forward_m_per_step = 0.08;
  c.left_m_per_step = -0.02;
  c.turn_ccw_rad_per_step = deg_to_rad(15.0);
  c.step_period_s = 0.52;
  c.head_type = HeadType::kAbsolute;
  c.head_tilt_rad = deg_to_rad(-20.0);
  c.head_pan_rad = deg_to_rad(30.0);
  const pwalk::ParaWalkParams p = to_para_walk(c, team);
  EXPECT_EQ(p.walk_type, WalkType::kFastTrot);
  EXPECT_EQ(p.pg, 65);
  EXPECT_NEAR(p.forward_cm, 8.0, 1e-9);
  EXPECT_NEAR(p.left_cm, -2.0, 1e-9);
  EXPECT_NEAR(p.turn_ccw_deg, 15.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.hf_mm, 73.0);  // the fast trot's table stance
  EXPECT_EQ(p.head_type, pwalk::kHeadAbsolute);
  EXPECT_NEAR(p.tilt_deg, -20.0, 1e-9);
  EXPECT_NEAR(p.pan_deg, 30.0, 1e-9);
  EXPECT_TRUE(pwalk::validate(p).ok());
}

TEST(PWalkMotion, OtherStepPeriodKeepsTheVelocityAndRangesAreClamped) {
  TeamWalkDef team;  // trot, PG 80 (0.64 s)
  WalkCommand c;
  c.forward_m_per_step = 0.032;  // over 0.32 s: 0.1 m/s
  c.step_period_s = 0.32;
  EXPECT_NEAR(to_para_walk(c, team).forward_cm, 6.4, 1e-9);
  c.forward_m_per_step = 1.0;
  c.left_m_per_step = -1.0;
  c.turn_ccw_rad_per_step = 5.0;
  c.step_period_s = 0.64;
  const pwalk::ParaWalkParams p = to_para_walk(c, team);
  EXPECT_DOUBLE_EQ(p.forward_cm, 10.0);
  EXPECT_DOUBLE_EQ(p.left_cm, -8.0);
  EXPECT_DOUBLE_EQ(p.turn_ccw_deg, 60.0);
  EXPECT_TRUE(pwalk::validate(p).ok());
  c.walk_type = WalkType::kHeadOnly;
  EXPECT_EQ(to_para_walk(c, team).walk_type, WalkType::kHeadOnly);
  EXPECT_DOUBLE_EQ(to_para_walk(c, team).forward_cm, 0.0);
}

TEST(PWalkMotion, WalkingMovesTheLegsAndReportsPWalksOdometry) {
  RobotModel model;
  TeamWalkDef walk;
  PWalkMotion motion(model, walk);
  WalkCommand c;
  c.forward_m_per_step = 0.064;  // 0.1 m/s at 0.64 s per step
  double dx = 0.0;
  std::array<double, 12> first = motion.step(c).frames[0].leg_rad;
  bool legs_moved = false;
  for (int t = 0; t < 32; ++t) {  // 2 steps
    const MotionOutput out = motion.step(c);
    dx += out.odometry.dx_m;
    for (int j = 0; j < 12; ++j) legs_moved = legs_moved || std::abs(out.frames[4].leg_rad[j] - first[j]) > 0.05;
  }
  EXPECT_TRUE(legs_moved);
  EXPECT_NEAR(dx, 0.1 * 32 * 0.04, 0.005);
}

TEST(PWalkMotion, WalkProfileGivesTheStanceOfItsWalkTypeOnly) {
  TeamWalkDef walk;
  walk.walk_type = WalkType::kFastTrot;
  walk.pg = 55;
  WalkProfile profile;
  profile.walk_type = WalkType::kFastTrot;
  profile.pg = 55;
  profile.hf_mm = 77;
  profile.hb_mm = 91;
  profile.hdf_mm = 12;
  profile.hdb_mm = 14;
  profile.ffo_mm = 40;
  profile.fso_mm = 15;
  profile.bfo_mm = -30;
  profile.bso_mm = 25;
  walk.profile = profile;
  WalkCommand cmd;
  cmd.walk_type = WalkType::kFastTrot;
  const pwalk::ParaWalkParams p = to_para_walk(cmd, walk);
  EXPECT_EQ(p.pg, 55);
  EXPECT_EQ(p.hf_mm, 77);
  EXPECT_EQ(p.bso_mm, 25);
  cmd.walk_type = WalkType::kTrot;  // the trot keeps its table stance
  const pwalk::ParaWalkParams trot = to_para_walk(cmd, walk);
  EXPECT_EQ(trot.hf_mm, pwalk::default_params(WalkType::kTrot).hf_mm);
}

TEST(PWalkMotion, OdometryUsesTheRobotModelsCalibrationAndTheProfilesForItsType) {
  RobotModel model;
  model.odometry_calibration[1].forward_gain = 0.5;
  TeamWalkDef walk;  // trot, PG 80
  WalkCommand cmd;
  cmd.walk_type = WalkType::kTrot;
  cmd.forward_m_per_step = 0.04;
  cmd.step_period_s = 0.64;
  auto forward_after = [&](const TeamWalkDef& t) {
    PWalkMotion m(model, t);
    double x = 0.0;
    for (int tick = 0; tick < 64; ++tick) x += m.step(cmd).odometry.dx_m;
    return x;
  };
  const double half = forward_after(walk);
  WalkProfile profile = WalkProfile();
  profile.walk_type = WalkType::kTrot;
  profile.pg = 80;
  profile.hf_mm = 100;
  profile.hb_mm = 120;
  profile.hdf_mm = 15;
  profile.hdb_mm = 18;
  profile.ffo_mm = 25;
  profile.fso_mm = 20;
  profile.bfo_mm = -25;
  profile.bso_mm = 20;
  OdometryCalibration own;
  own.forward_gain = 0.25;
  profile.odometry = own;
  walk.profile = profile;
  const double quarter = forward_after(walk);
  EXPECT_GT(half, 0.0);
  EXPECT_NEAR(quarter, 0.5 * half, 1e-9);
}

TEST(PWalkMotion, StandingCommandGivesNoOdometryAndTheHeadFollows) {
  RobotModel model;
  TeamWalkDef walk;
  PWalkMotion motion(model, walk);
  WalkCommand c;
  c.head_type = HeadType::kAbsolute;
  c.head_pan_rad = 0.5;
  MotionOutput out;
  for (int t = 0; t < 10; ++t) out = motion.step(c);
  EXPECT_DOUBLE_EQ(out.odometry.dx_m, 0.0);
  EXPECT_DOUBLE_EQ(out.odometry.dheading_rad, 0.0);
  EXPECT_NEAR(out.frames[4].head_pan_rad, 0.5, 1e-6);
}

}  // namespace
}  // namespace legged::robot
