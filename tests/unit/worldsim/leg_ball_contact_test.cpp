// The ball against the front forearms (worldsim/physics/leg_ball_contact.h):
// a forearm that moves into the ball pushes it along the contact's
// horizontal normal with the collision's speed; one moving away, or one
// that does not reach the ball, does nothing; a push from above is
// bounded by the normal's floor.
#include "worldsim/physics/leg_ball_contact.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged::worldsim {
namespace {

constexpr double kBallRadiusM = 0.0425;
constexpr double kFrameS = 0.008;

// A standing pose: every leg A1 10 deg, A2 0, knee 30 deg.
LegJoints standing() {
  LegJoints j{};
  for (int leg = 0; leg < 4; ++leg) {
    j[3 * leg] = 10.0 * kPi / 180.0;
    j[3 * leg + 2] = 30.0 * kPi / 180.0;
  }
  return j;
}

// The same with the front left leg's A2 swung forward by `deg`.
LegJoints front_left_swung(double deg) {
  LegJoints j = standing();
  j[1] += deg * kPi / 180.0;
  return j;
}

// The ball placed just ahead of the front left paw of `joints`, overlapping
// its capsule by `overlap_mm` (at the paw's side offset, resting on the carpet).
Vec2 ball_ahead_of_paw(const LegJoints& joints, double overlap_mm, const LegBallContactDef& def) {
  const ForearmMm f = front_forearms_mm(joints)[0];
  const double r_mm = 1000.0 * kBallRadiusM;
  // The paw is near the carpet; the ball's centre is r up, so the gap in f
  // that makes the 3D distance r + rho - overlap:
  const double dh = r_mm - f.paw_h;
  const double want = r_mm + def.forearm_radius_mm - overlap_mm;
  const double df = std::sqrt(std::max(0.0, want * want - dh * dh));
  return Vec2{f.paw_f + df, f.paw_s} * 0.001;
}

TEST(LegBallContact, APawMovingIntoTheBallPushesItForward) {
  const LegBallContactDef def;
  const LegJoints before = standing(), after = front_left_swung(6.0);
  const Vec2 ball = ball_ahead_of_paw(after, 2.0, def);
  const BallPush p = push_ball(before, after, Pose2D{}, Vec2{}, ball, Vec2{}, kBallRadiusM, kFrameS, def);
  EXPECT_TRUE(p.touched);
  EXPECT_GT(p.delta_v_mps.x, 0.1);
  EXPECT_LT(std::abs(p.delta_v_mps.y), 0.5 * p.delta_v_mps.x);
  // The paw's own speed bounds the push: (1 + e) v / (floor of |n_h|).
  const ForearmMm a = front_forearms_mm(before)[0], b = front_forearms_mm(after)[0];
  const double paw_speed = std::sqrt(std::pow(b.paw_f - a.paw_f, 2) + std::pow(b.paw_s - a.paw_s, 2) +
                                     std::pow(b.paw_h - a.paw_h, 2)) / (1000.0 * kFrameS);
  EXPECT_LE(p.delta_v_mps.norm(), (1.0 + def.restitution) * paw_speed / def.min_horizontal_normal + 1e-9);
}

TEST(LegBallContact, TheBodysHeadingTurnsThePush) {
  const LegBallContactDef def;
  const LegJoints before = standing(), after = front_left_swung(6.0);
  const Vec2 rel = ball_ahead_of_paw(after, 2.0, def);
  const Pose2D body{0.3, -0.2, kPi / 2};
  const BallPush turned = push_ball(before, after, body, Vec2{}, body.to_parent(rel), Vec2{}, kBallRadiusM, kFrameS, def);
  const BallPush plain = push_ball(before, after, Pose2D{}, Vec2{}, rel, Vec2{}, kBallRadiusM, kFrameS, def);
  EXPECT_NEAR(turned.delta_v_mps.x, -plain.delta_v_mps.y, 1e-9);
  EXPECT_NEAR(turned.delta_v_mps.y, plain.delta_v_mps.x, 1e-9);
}

TEST(LegBallContact, APawMovingAwayOrABallOutOfReachGetsNoPush) {
  const LegBallContactDef def;
  const LegJoints forward = front_left_swung(6.0), back = standing();
  // Touching, but the paw swings back, away from the ball.
  const BallPush away = push_ball(forward, back, Pose2D{}, Vec2{}, ball_ahead_of_paw(back, 2.0, def), Vec2{},
                                  kBallRadiusM, kFrameS, def);
  EXPECT_TRUE(away.touched);
  EXPECT_EQ(away.delta_v_mps.x, 0.0);
  EXPECT_EQ(away.delta_v_mps.y, 0.0);
  // A ball a few millimetres beyond the capsule.
  const BallPush apart = push_ball(back, forward, Pose2D{}, Vec2{}, ball_ahead_of_paw(forward, -3.0, def), Vec2{},
                                   kBallRadiusM, kFrameS, def);
  EXPECT_FALSE(apart.touched);
  EXPECT_EQ(apart.delta_v_mps.norm(), 0.0);
}

TEST(LegBallContact, ABallAlreadyFasterThanThePawIsLeftAlone) {
  const LegBallContactDef def;
  const LegJoints before = standing(), after = front_left_swung(6.0);
  const BallPush p = push_ball(before, after, Pose2D{}, Vec2{}, ball_ahead_of_paw(after, 2.0, def), Vec2{5.0, 0.0},
                               kBallRadiusM, kFrameS, def);
  EXPECT_TRUE(p.touched);
  EXPECT_EQ(p.delta_v_mps.norm(), 0.0);
}

}  // namespace
}  // namespace legged::worldsim
