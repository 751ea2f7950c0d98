// Bodies moved by their legs: paw placement from the joints, ground
// contact, the rigid motion that keeps ground paws put, the motor speed
// limit, the world's legs_move_bodies mode and the kick.
#include "worldsim/physics/leg_locomotion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/body/body_geometry.h"
#include "robot/motion/pwalk/pwalk.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {
namespace {

namespace pw = legged::robot::pwalk;

pw::ParaWalkParams walk(WalkType type, double fwd, double left, double turn) {
  pw::ParaWalkParams p = pw::default_params(type);
  p.forward_cm = fwd;
  p.left_cm = left;
  p.turn_ccw_deg = turn;
  return p;
}

// Drives one LegDrive with PWalk for warmup + measured ticks; returns the
// body motion summed over the measured ticks (body frame, small turns).
PlanarMotion walk_legs(const pw::ParaWalkParams& p, double motor_dps, int warmup, int measured) {
  pw::PWalk pwalk;
  LegDriveDef def;
  def.joint_max_speed_radps = deg_to_rad(motor_dps);
  LegDrive legs(def);
  Pose2D pose;
  for (int t = 0; t < warmup + measured; ++t) {
    pwalk.request(p);
    for (const pw::JointFrame& f : pwalk.next_tick()) {
      const PlanarMotion m = legs.frame(f.leg_rad);
      if (t >= warmup) pose = pose.moved_by(m.dx_m, m.dy_m, m.dheading_rad);
    }
  }
  return {pose.x_m, pose.y_m, pose.heading_rad};
}

TEST(LegLocomotion, StandingPosePutsEveryPawOnTheGroundAtItsHome) {
  const pw::PWalk pwalk;  // starts standing at the trot stance
  pw::PWalk copy = pwalk;
  const auto frames = copy.next_tick();
  const GroundContact c = ground_contact(paws_in_body(frames[0].leg_rad), 1.0);
  const pw::ParaWalkParams p = pw::default_params(WalkType::kTrot);
  EXPECT_NEAR(c.pitch_rad, body::body_pitch_rad(p.hf_mm, p.hb_mm), 1e-6);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_TRUE(c.on_ground[leg]) << leg;
    EXPECT_NEAR(c.height_mm[leg], 0.0, 1e-6) << leg;
    EXPECT_NEAR(std::abs(c.y_mm[leg]), body::kLegLateralMm + 20.0, 1e-6) << leg;
  }
  // Front and rear homes are 25 mm ahead of / behind their joints' ground
  // points, which the pitch brings 130 cos(pitch) mm apart.
  EXPECT_NEAR(c.x_mm[body::kFrontLeft] - c.x_mm[body::kRearLeft],
              body::kShoulderToHipMm * std::cos(c.pitch_rad) + p.ffo_mm - p.bfo_mm, 1e-6);
}

TEST(LegLocomotion, LiftedPawIsNotOnTheGround) {
  pw::PWalk pwalk;
  for (int t = 0; t < 30; ++t) {
    pwalk.request(walk(WalkType::kTrot, 6.0, 0.0, 0.0));
    const auto frames = pwalk.next_tick();
    const GroundContact c = ground_contact(paws_in_body(frames[4].leg_rad), 1.0);
    for (int leg = 0; leg < 4; ++leg) {
      const double h = pwalk.last_tick_trace()[4].paw[leg].h_mm;
      EXPECT_EQ(c.on_ground[leg], h <= 1.0) << "tick " << t << " leg " << leg;
    }
  }
}

TEST(LegLocomotion, RigidMotionRecoversAKnownPlanarMove) {
  GroundContact before, now;
  const double dx = 3.0, dy = -1.5, th = 0.02;  // mm, rad: the body's move
  const double px[4] = {90, 90, -90, -90}, py[4] = {80, -80, 80, -80};
  for (int i = 0; i < 4; ++i) {
    before.x_mm[i] = px[i];
    before.y_mm[i] = py[i];
    // The same carpet point seen from the moved body.
    const double ux = px[i] - dx, uy = py[i] - dy;
    now.x_mm[i] = std::cos(th) * ux + std::sin(th) * uy;
    now.y_mm[i] = -std::sin(th) * ux + std::cos(th) * uy;
  }
  const PlanarMotion m = rigid_motion_keeping(before, now, {true, false, false, true});
  EXPECT_NEAR(m.dx_m, dx * 1e-3, 1e-9);
  EXPECT_NEAR(m.dy_m, dy * 1e-3, 1e-9);
  EXPECT_NEAR(m.dheading_rad, th, 1e-9);
  EXPECT_DOUBLE_EQ(rigid_motion_keeping(before, now, {false, false, false, false}).dx_m, 0.0);
}

TEST(LegLocomotion, TrotStrideMovesTheBodyByTheStepForwardAndSideways) {
  // 40 ticks = 1600 ms = 2.5 steps of 640 ms: 25 cm at 10 cm per step.
  const PlanarMotion f = walk_legs(walk(WalkType::kTrot, 10.0, 0.0, 0.0), 5000.0, 32, 40);
  EXPECT_NEAR(f.dx_m, 0.25, 0.01);
  EXPECT_NEAR(f.dy_m, 0.0, 0.002);
  const PlanarMotion s = walk_legs(walk(WalkType::kTrot, 0.0, 4.0, 0.0), 5000.0, 32, 40);
  EXPECT_NEAR(s.dy_m, 0.10, 0.005);
  EXPECT_NEAR(s.dx_m, 0.0, 0.002);
}

TEST(LegLocomotion, TurningStrideTurnsTheBodyLessThanAskedBecausePawsLieOutsideTheJointCircle) {
  // PWalk strokes each paw by T x 88.5 mm (the joint circle) but the trot's
  // paws stand about 120 mm from the centre.
  const PlanarMotion t = walk_legs(walk(WalkType::kTrot, 0.0, 0.0, 20.0), 5000.0, 32, 40);
  const double asked = deg_to_rad(20.0) * 2.5;
  EXPECT_GT(t.dheading_rad, 0.6 * asked);
  EXPECT_LT(t.dheading_rad, 0.85 * asked);
}

TEST(LegLocomotion, SlowMotorsLoseStrideInsteadOfGainingSpeed) {
  const PlanarMotion fast = walk_legs(walk(WalkType::kTrot, 10.0, 0.0, 0.0), 5000.0, 32, 80);
  const PlanarMotion slow = walk_legs(walk(WalkType::kTrot, 10.0, 0.0, 0.0), 200.0, 32, 80);
  EXPECT_GT(slow.dx_m, 0.0);
  EXPECT_LT(slow.dx_m, 0.9 * fast.dx_m);
}

// A world with only red-1 on the field, walking on its legs.
std::unique_ptr<World> legs_world(const Pose2D& pose, double kick_p = 0.8) {
  WorldDef def;
  def.physics.legs_move_bodies = true;
  def.physics.walk_speed_noise_fraction = 0.0;
  def.physics.walk_turn_noise_fraction = 0.0;
  def.physics.kick_success_probability = kick_p;
  auto w = std::make_unique<World>(def);
  for (int i = 1; i < kMaxRobots; ++i) w->set_active(i, false);
  w->place_robot(0, pose);
  w->place_ball({1.3, -0.9});
  return w;
}

RobotCommand legs_command(const std::array<pw::JointFrame, 5>& frames, WalkType walk_type) {
  RobotCommand c;
  c.present = true;
  c.has_leg_frames = true;
  c.walk_type = walk_type;
  for (int k = 0; k < 5; ++k) c.leg_frames[k] = frames[k].leg_rad;
  return c;
}

TEST(LegLocomotionWorld, BodyWalksOnItsLegsAndStandsWithoutLegFrames) {
  auto w = legs_world({-1.0, 0.0, 0.0});
  pw::PWalk pwalk;
  std::array<RobotCommand, kMaxRobots> cmds{};
  for (int t = 0; t < 100; ++t) {  // 4 s at 10 cm per 0.64 s step
    pwalk.request(walk(WalkType::kTrot, 10.0, 0.0, 0.0));
    cmds[0] = legs_command(pwalk.next_tick(), WalkType::kTrot);
    w->step(cmds);
  }
  const Pose2D after = w->robot(0).pose;
  EXPECT_GT(after.x_m, -1.0 + 0.45);
  EXPECT_LT(after.x_m, -1.0 + 0.64);
  EXPECT_NEAR(after.y_m, 0.0, 0.02);
  // A walk velocity without leg frames does not move a body in legs mode.
  RobotCommand direct;
  direct.present = true;
  direct.forward_mps = 0.2;
  cmds[0] = direct;
  for (int t = 0; t < 25; ++t) w->step(cmds);
  EXPECT_NEAR(w->robot(0).pose.x_m, after.x_m, 1e-3);
}

// Holds the ball against the chest and plays PWalk's kick.
Vec2 kick_ball(double success_p, double ball_ahead_m, int* kicks) {
  auto w = legs_world({0.0, 0.0, 0.0}, success_p);
  w->place_ball({0.12 + ball_ahead_m, 0.0});
  pw::PWalk pwalk;
  std::array<RobotCommand, kMaxRobots> cmds{};
  pw::ParaWalkParams kick = pw::default_params(WalkType::kTrot);
  kick.walk_type = WalkType::kKick;
  for (int t = 0; t < 15; ++t) {
    if (t == 0) pwalk.request(kick);
    cmds[0] = legs_command(pwalk.next_tick(), t < 12 ? WalkType::kKick : WalkType::kTrot);
    w->step(cmds);
  }
  *kicks = w->robot(0).kicks;
  return w->ball().position_m;
}

TEST(LegLocomotionWorld, KickLaunchesABallInTheChestZoneForward) {
  int kicks = 0;
  const Vec2 ball = kick_ball(1.0, 0.045, &kicks);
  EXPECT_EQ(kicks, 1);
  EXPECT_GT(ball.x, 0.3);
  EXPECT_LT(std::abs(ball.y), 0.5 * ball.x);
}

TEST(LegLocomotionWorld, KickMissesWhenItFailsOrTheBallIsAway) {
  int kicks = 0;
  Vec2 ball = kick_ball(0.0, 0.045, &kicks);
  EXPECT_EQ(kicks, 0);
  EXPECT_LT(ball.x, 0.25);
  ball = kick_ball(1.0, 0.4, &kicks);  // ball 40 cm ahead: not in the chest zone
  EXPECT_EQ(kicks, 0);
  EXPECT_NEAR(ball.x, 0.52, 1e-3);
}

// The world reads only the leg frames: the kick's frames kick whatever the
// request's walk type says, and a trot with the ball at the chest does not.
TEST(LegLocomotionWorld, KickComesFromTheLegFramesNotTheWalkType) {
  auto w = legs_world({0.0, 0.0, 0.0}, 1.0);
  w->place_ball({0.165, 0.0});
  pw::PWalk pwalk;
  pw::ParaWalkParams kick = pw::default_params(WalkType::kTrot);
  kick.walk_type = WalkType::kKick;
  pwalk.request(kick);
  std::array<RobotCommand, kMaxRobots> cmds{};
  for (int t = 0; t < 12; ++t) {
    cmds[0] = legs_command(pwalk.next_tick(), WalkType::kTrot);  // mislabelled: a trot
    w->step(cmds);
  }
  EXPECT_EQ(w->robot(0).kicks, 1);

  auto trot = legs_world({0.0, 0.0, 0.0}, 1.0);
  pw::PWalk walker;
  for (int t = 0; t < 50; ++t) {
    trot->place_ball(trot->robot(0).pose.to_parent({0.165, 0.0}));  // held at the chest
    walker.request(walk(WalkType::kFastTrot, 10.0, 0.0, 0.0));
    cmds[0] = legs_command(walker.next_tick(), WalkType::kKick);  // mislabelled: a kick
    trot->step(cmds);
  }
  EXPECT_EQ(trot->robot(0).kicks + trot->robot(0).failed_kicks, 0);
}

TEST(LegLocomotionWorld, DefaultPhysicsMovesBodiesByTheirLegs) { EXPECT_TRUE(PhysicsDef().legs_move_bodies); }

TEST(LegLocomotionWorld, KickSucceedsAboutAsOftenAsConfigured) {
  int hits = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    WorldDef def;
    def.seed = seed;
    def.physics.legs_move_bodies = true;
    World w(def);
    for (int i = 1; i < kMaxRobots; ++i) w.set_active(i, false);
    w.place_robot(0, {0.0, 0.0, 0.0});
    w.place_ball({0.165, 0.0});
    pw::PWalk pwalk;
    pw::ParaWalkParams kick = pw::default_params(WalkType::kTrot);
    kick.walk_type = WalkType::kKick;
    pwalk.request(kick);
    std::array<RobotCommand, kMaxRobots> cmds{};
    for (int t = 0; t < 12; ++t) {
      cmds[0] = legs_command(pwalk.next_tick(), WalkType::kKick);
      w.step(cmds);
    }
    hits += w.robot(0).kicks;
  }
  EXPECT_GE(hits, 40);  // 0.8 x 60 = 48
  EXPECT_LE(hits, 56);
}

}  // namespace
}  // namespace legged::worldsim
