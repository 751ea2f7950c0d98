// Leg FK/IK and the ground-to-leg transform.
#include "common/body/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/body/body_geometry.h"
#include "common/core/geometry.h"
#include "common/core/rng.h"

namespace legged::body {
namespace {

double distance_mm(const LegPointMm& a, const LegPointMm& b) {
  return std::sqrt((a.x_mm - b.x_mm) * (a.x_mm - b.x_mm) + (a.y_mm - b.y_mm) * (a.y_mm - b.y_mm) +
                   (a.z_mm - b.z_mm) * (a.z_mm - b.z_mm));
}

void expect_within_limits(const LegAngles& a, const JointLimits& lim) {
  EXPECT_TRUE(std::isfinite(a.a1_rad) && std::isfinite(a.a2_rad) && std::isfinite(a.a3_rad));
  EXPECT_GE(a.a1_rad, lim.a1_min_rad);
  EXPECT_LE(a.a1_rad, lim.a1_max_rad);
  EXPECT_GE(a.a2_rad, lim.a2_min_rad);
  EXPECT_LE(a.a2_rad, lim.a2_max_rad);
  EXPECT_GE(a.a3_rad, lim.a3_min_rad);
  EXPECT_LE(a.a3_rad, lim.a3_max_rad);
}

TEST(LegFk, StraightLegReachesUpperPlusLowerStraightDown) {
  const LegPointMm p = leg_fk({0, 0, 0}, front_leg_model());
  EXPECT_NEAR(p.x_mm, 0.0, 1e-12);
  EXPECT_NEAR(p.y_mm, 134.0, 1e-12);
  EXPECT_NEAR(p.z_mm, 0.0, 1e-12);
}

TEST(LegFk, KneeAtRightAngleShowsTheHingeOffset) {
  // Hinge at (u, v) = (9, 64): a 90 degree knee puts the paw at
  // u = 9 + l2, v = 64 + 9, forward for a front leg and back for a rear leg.
  const LegPointMm front = leg_fk({0, 0, kPi / 2}, front_leg_model());
  EXPECT_NEAR(front.x_mm, 79.0, 1e-9);
  EXPECT_NEAR(front.y_mm, 73.0, 1e-9);
  const LegPointMm rear = leg_fk({0, 0, kPi / 2}, rear_leg_model());
  EXPECT_NEAR(rear.x_mm, -85.0, 1e-9);
  EXPECT_NEAR(rear.y_mm, 73.0, 1e-9);
}

TEST(LegFk, PositiveA2SwingsEveryPawForwardAndPositiveA1SwingsItOut) {
  for (const LegModel& leg : {front_leg_model(), rear_leg_model()}) {
    const LegPointMm base = leg_fk({0, 0, 0.6}, leg);
    const LegPointMm swung = leg_fk({0, 0.3, 0.6}, leg);
    const LegPointMm out = leg_fk({0.3, 0, 0.6}, leg);
    EXPECT_GT(swung.x_mm, base.x_mm);
    EXPECT_GT(out.z_mm, base.z_mm + 10.0);
  }
}

TEST(LegFk, LongestReachIsWithTheKneeSlightlyBent) {
  const LegModel leg = front_leg_model();
  const double expected = std::hypot(64.0, 9.0) + std::hypot(70.0, 9.0);
  EXPECT_NEAR(max_reach_mm(leg), expected, 1e-9);
  const LegPointMm p = leg_fk({0, 0, straight_knee_rad(leg)}, leg);
  EXPECT_NEAR(std::hypot(p.x_mm, p.y_mm), expected, 1e-9);
  EXPECT_GT(straight_knee_rad(leg), deg_to_rad(10));
  EXPECT_LT(straight_knee_rad(leg), deg_to_rad(20));
}

// The property: over the reachable workspace (the image of the IK joint box,
// sampled uniformly in joint space, 6000 points per leg type), IK finds a
// solution without clamping whose FK is the target to 0.01 mm, and it is the
// sampled solution (the box maps one to one).
TEST(LegIk, FkOfIkReturnsTheTargetOverTheReachableWorkspace) {
  RngStream rng(20000, 7);
  for (const LegModel& leg : {front_leg_model(), rear_leg_model()}) {
    const JointLimits& lim = leg.limits;
    const double margin = 1e-4;
    double worst_mm = 0.0;
    for (int i = 0; i < 6000; ++i) {
      const LegAngles sampled{rng.uniform(lim.a1_min_rad + margin, lim.a1_max_rad - margin),
                              rng.uniform(lim.a2_min_rad + margin, lim.a2_max_rad - margin),
                              rng.uniform(straight_knee_rad(leg) + margin, lim.a3_max_rad - margin)};
      const LegPointMm target = leg_fk(sampled, leg);
      const LegIkResult ik = leg_ik(target, leg);
      ASSERT_FALSE(ik.clamped) << i;
      const double err = distance_mm(leg_fk(ik.angles, leg), target);
      worst_mm = std::max(worst_mm, err);
      ASSERT_LT(err, 0.01) << i;
      EXPECT_NEAR(ik.angles.a1_rad, sampled.a1_rad, 1e-5);
      EXPECT_NEAR(ik.angles.a2_rad, sampled.a2_rad, 1e-5);
      EXPECT_NEAR(ik.angles.a3_rad, sampled.a3_rad, 1e-5);
    }
    EXPECT_LT(worst_mm, 1e-6);
  }
}

TEST(LegIk, A2AgreesWithTheAppendixAcosFormula) {
  RngStream rng(20000, 8);
  const LegModel leg = front_leg_model();
  for (int i = 0; i < 500; ++i) {
    const LegAngles sampled{rng.uniform(-0.15, 1.5), rng.uniform(-2.0, 2.0), rng.uniform(0.4, 2.5)};
    const LegPointMm p = leg_fk(sampled, leg);
    const LegAngles a = leg_ik(p, leg).angles;
    const double u = 2 * 9.0 * std::pow(std::sin(a.a3_rad / 2), 2) + 70.0 * std::sin(a.a3_rad);
    const double v = 64.0 + 2 * 9.0 * std::sin(a.a3_rad / 2) * std::cos(a.a3_rad / 2) + 70.0 * std::cos(a.a3_rad);
    const double c1 = std::cos(a.a1_rad);
    const double acos_a2 = std::acos((p.y_mm * v * c1 + u * p.x_mm) / (u * u + v * v * c1 * c1));
    EXPECT_NEAR(std::abs(a.a2_rad), acos_a2, 1e-6);
    EXPECT_NEAR(a.a1_rad, std::asin(p.z_mm / v), 1e-9);
  }
}

TEST(LegIk, UnreachableTargetsGiveFiniteClampedAnglesInsideTheLimits) {
  RngStream rng(20000, 9);
  for (const LegModel& leg : {front_leg_model(), rear_leg_model()}) {
    for (int i = 0; i < 2000; ++i) {
      // Directions from anywhere; distances beyond the reach or inside the
      // folded knee's minimum.
      const double dir_x = rng.normal(), dir_y = rng.normal(), dir_z = rng.normal();
      const double n = std::sqrt(dir_x * dir_x + dir_y * dir_y + dir_z * dir_z);
      const double r =
          (i % 2 == 0) ? rng.uniform(max_reach_mm(leg) + 0.5, 400.0) : rng.uniform(0.0, min_reach_mm(leg) - 0.5);
      const LegPointMm target{dir_x / n * r, dir_y / n * r, dir_z / n * r};
      const LegIkResult ik = leg_ik(target, leg);
      EXPECT_TRUE(ik.clamped) << i;
      expect_within_limits(ik.angles, leg.limits);
    }
  }
}

TEST(LegIk, TargetsOutsideTheJointLimitsAtReachableDistanceAreClamped) {
  const LegModel leg = front_leg_model();
  // 100 mm straight in under the body: A1 would be about -90 degrees.
  const LegIkResult under = leg_ik({0, 0, -100}, leg);
  EXPECT_TRUE(under.clamped);
  expect_within_limits(under.angles, leg.limits);
  // 100 mm straight up: A2 would be about 180 degrees.
  const LegIkResult up = leg_ik({0, -100, 0}, leg);
  EXPECT_TRUE(up.clamped);
  expect_within_limits(up.angles, leg.limits);
}

TEST(LegIk, NonFiniteTargetGivesFiniteClampedAngles) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const LegIkResult ik = leg_ik({nan, 80, 0}, rear_leg_model());
  EXPECT_TRUE(ik.clamped);
  expect_within_limits(ik.angles, rear_leg_model().limits);
}

TEST(LegIk, OverreachIsMovedOntoTheShellAlongTheSameRay) {
  const LegModel leg = rear_leg_model();
  const LegIkResult ik = leg_ik({0, 300, 0}, leg);
  EXPECT_TRUE(ik.clamped);
  const LegPointMm reached = leg_fk(ik.angles, leg);
  EXPECT_NEAR(reached.x_mm, 0.0, 1e-6);
  EXPECT_NEAR(reached.y_mm, max_reach_mm(leg), 1e-6);
}

TEST(GroundTransform, LevelBodyMapsGroundStraightToTheLegFrame) {
  const LegPointMm p = ground_to_leg({30, 15, 10}, 100, 0.0);
  EXPECT_NEAR(p.x_mm, 30, 1e-12);
  EXPECT_NEAR(p.y_mm, 90, 1e-12);
  EXPECT_NEAR(p.z_mm, 15, 1e-12);
}

TEST(GroundTransform, NoseDownBodySeesThePawBelowTheShoulderAsAheadAlongItsTop) {
  const double pitch = body_pitch_rad(73, 97);
  EXPECT_NEAR(std::sin(pitch), 24.0 / 130.0, 1e-12);
  const LegPointMm p = ground_to_leg({0, 0, 0}, 73, pitch);
  EXPECT_NEAR(p.x_mm, 73 * std::sin(pitch), 1e-12);
  EXPECT_NEAR(p.y_mm, 73 * std::cos(pitch), 1e-12);
}

TEST(GroundTransform, LegToGroundInvertsGroundToLeg) {
  RngStream rng(20000, 10);
  for (int i = 0; i < 200; ++i) {
    const GroundPointMm g{rng.uniform(-60, 60), rng.uniform(-20, 60), rng.uniform(0, 30)};
    const double h = rng.uniform(60, 130), pitch = rng.uniform(-0.4, 0.4);
    const GroundPointMm back = leg_to_ground(ground_to_leg(g, h, pitch), h, pitch);
    EXPECT_NEAR(back.f_mm, g.f_mm, 1e-9);
    EXPECT_NEAR(back.s_mm, g.s_mm, 1e-9);
    EXPECT_NEAR(back.h_mm, g.h_mm, 1e-9);
  }
}

}  // namespace
}  // namespace legged::body
