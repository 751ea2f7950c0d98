// The rectangular locus: stroke ends, edge timing, constant ground speed.
#include "robot/motion/pwalk/locus.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/body/body_geometry.h"
#include "common/core/geometry.h"

namespace legged::robot::pwalk {
namespace {

TEST(PawLocus, ForwardStrokeRunsFromAheadOfHomeToBehindIt) {
  const PawLocus l = make_paw_locus(body::kFrontLeft, {40, 0, 0}, 33, 20, 16);
  EXPECT_DOUBLE_EQ(l.touchdown.f_mm, 53);
  EXPECT_DOUBLE_EQ(l.liftoff.f_mm, 13);
  EXPECT_DOUBLE_EQ(l.touchdown.s_mm, 20);
  EXPECT_DOUBLE_EQ(l.liftoff.s_mm, 20);
}

TEST(PawLocus, LeftStrokeMovesLeftPawsInwardAndRightPawsOutward) {
  // Walking left, paws move right relative to the body on the ground: in
  // for a left leg, out for a right leg.
  const PawLocus left = make_paw_locus(body::kFrontLeft, {0, 30, 0}, 25, 20, 15);
  const PawLocus right = make_paw_locus(body::kRearRight, {0, 30, 0}, -25, 20, 18);
  EXPECT_GT(left.touchdown.s_mm, left.liftoff.s_mm);
  EXPECT_LT(right.touchdown.s_mm, right.liftoff.s_mm);
  EXPECT_DOUBLE_EQ(left.touchdown.s_mm - left.liftoff.s_mm, 30);
}

TEST(PawLocus, TurnIsATangentialStrokeOfArcLengthTurnTimesRadius) {
  const double turn = deg_to_rad(20);
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const PawLocus l = make_paw_locus(leg, {0, 0, turn}, 0, 0, 15);
    const double df = l.touchdown.f_mm - l.liftoff.f_mm;
    const double ds = l.touchdown.s_mm - l.liftoff.s_mm;
    EXPECT_NEAR(std::hypot(df, ds), turn * std::hypot(body::kLegForwardMm, body::kLegLateralMm), 1e-9);
    // Tangential: perpendicular to the joint's radius (in the body frame).
    const body::PlanPointMm j = body::leg_joint_plan_mm(leg);
    EXPECT_NEAR(df * j.x_mm + body::side_sign(leg) * ds * j.y_mm, 0.0, 1e-9);
  }
}

TEST(PawLocus, GroundStrokeTakesAsLongAsTheOtherThreeEdgesTogether) {
  for (int pg : {5, 65, 80, 200}) {
    // Edges start on half frames (odd PG); sample 8 times a frame, between
    // the sample points any edge boundary can fall on.
    int ground = 0, air = 0;
    for (int i = 0; i < 16 * pg; ++i) {
      (locus_edge(pg, (i + 0.5) / 8.0) == LocusEdge::kGround ? ground : air)++;
    }
    EXPECT_EQ(ground, 8 * pg);
    EXPECT_EQ(air, 8 * pg);
    EXPECT_EQ(2 * frames_up(pg) + frames_back(pg), pg);
  }
}

TEST(PawLocus, GroundPointsAreEquallySpacedInAStraightLine) {
  const int pg = 65;
  const PawLocus l = make_paw_locus(body::kFrontRight, {40, 10, 0.1}, 33, 20, 16);
  const body::GroundPointMm first = locus_point(l, pg, -32);
  const body::GroundPointMm second = locus_point(l, pg, -31);
  const double step_f = second.f_mm - first.f_mm, step_s = second.s_mm - first.s_mm;
  for (int t = -32; t <= 32; ++t) {
    const body::GroundPointMm g = locus_point(l, pg, t);
    EXPECT_EQ(g.h_mm, 0.0) << t;
    EXPECT_NEAR(g.f_mm, first.f_mm + (t + 32) * step_f, 1e-9) << t;
    EXPECT_NEAR(g.s_mm, first.s_mm + (t + 32) * step_s, 1e-9) << t;
  }
  // The stroke covers the touchdown-to-liftoff distance in PG frames.
  EXPECT_NEAR(std::hypot(step_f, step_s) * pg,
              std::hypot(l.touchdown.f_mm - l.liftoff.f_mm, l.touchdown.s_mm - l.liftoff.s_mm), 1e-9);
}

TEST(PawLocus, HomePositionsAreTheMiddlesOfBottomAndTopEdges) {
  const int pg = 80;
  const PawLocus l = make_paw_locus(body::kRearLeft, {30, -10, 0.2}, -25, 20, 18);
  const body::GroundPointMm bottom = locus_point(l, pg, 0);
  const body::GroundPointMm top = locus_point(l, pg, pg);
  EXPECT_NEAR(bottom.f_mm, -25, 1e-9);
  EXPECT_NEAR(bottom.s_mm, 20, 1e-9);
  EXPECT_EQ(bottom.h_mm, 0.0);
  EXPECT_NEAR(top.f_mm, -25, 1e-9);
  EXPECT_NEAR(top.s_mm, 20, 1e-9);
  EXPECT_NEAR(top.h_mm, 18, 1e-12);
}

TEST(PawLocus, IsClosedAndContinuousAroundTheCycle) {
  const int pg = 65;
  const PawLocus l = make_paw_locus(body::kFrontLeft, {40, 0, 0}, 33, 20, 16);
  for (double t = 0; t < 2 * pg; t += 0.25) {
    const body::GroundPointMm a = locus_point(l, pg, t), b = locus_point(l, pg, t + 0.25);
    EXPECT_LT(std::abs(a.f_mm - b.f_mm) + std::abs(a.h_mm - b.h_mm), 2.0) << t;
  }
  const body::GroundPointMm start = locus_point(l, pg, 0), wrapped = locus_point(l, pg, 2 * pg);
  EXPECT_NEAR(start.f_mm, wrapped.f_mm, 1e-9);
}

TEST(Canter, IsTenMillimetresPeakToPeakOncePerStepAndZeroAtHome) {
  EXPECT_NEAR(canter_offset_mm(80, 20) - canter_offset_mm(80, 60), 10.0, 1e-12);
  EXPECT_NEAR(canter_offset_mm(80, 0), 0.0, 1e-12);
  EXPECT_NEAR(canter_offset_mm(80, 80), 0.0, 1e-9);
  EXPECT_NEAR(canter_offset_mm(80, 20), canter_offset_mm(80, 100), 1e-9);
}

}  // namespace
}  // namespace legged::robot::pwalk
