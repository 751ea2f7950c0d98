#include "common/field/field_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged {
namespace {

TEST(FieldModel, BeaconsSitOutsideTheBorderWithPinkOnTopOnOneSide) {
  FieldModel f;
  int pink_top = 0;
  for (const Beacon& b : f.beacons()) {
    EXPECT_FALSE(f.inside_field(b.position_m)) << b.name;
    EXPECT_TRUE(b.top == ColourClass::kPink || b.bottom == ColourClass::kPink) << b.name;
    const bool top = b.top == ColourClass::kPink;
    EXPECT_EQ(top, b.position_m.y > 0) << b.name;
    pink_top += top;
  }
  EXPECT_EQ(pink_top, 3);
  // The beacon nearest the yellow goal on the +y side is pink over yellow.
  EXPECT_EQ(f.beacons()[0].name, "pink-yellow");
  EXPECT_GT(f.beacons()[0].position_m.x, 1.5);
}

TEST(FieldModel, BevelledCornersAreOutside) {
  FieldModel f;
  EXPECT_TRUE(f.inside_field({0, 0}));
  EXPECT_TRUE(f.inside_field({1.4, 0.9}));
  EXPECT_FALSE(f.inside_field({1.49, 0.99}));  // in the bevel
  EXPECT_FALSE(f.inside_field({1.6, 0}));
}

TEST(FieldModel, GoalAndPenaltyRegions) {
  FieldModel f;
  EXPECT_TRUE(f.in_goal({1.55, 0.1}, GoalColour::kYellow));
  EXPECT_FALSE(f.in_goal({1.45, 0.1}, GoalColour::kYellow));
  EXPECT_FALSE(f.in_goal({1.55, 0.4}, GoalColour::kYellow));  // beside the mouth
  EXPECT_TRUE(f.in_goal({-1.6, -0.2}, GoalColour::kBlue));
  EXPECT_TRUE(f.in_penalty_region({-1.2, 0.3}, GoalColour::kBlue));
  EXPECT_FALSE(f.in_penalty_region({-0.7, 0.3}, GoalColour::kBlue));
  EXPECT_FALSE(f.in_penalty_region({-1.2, 0.6}, GoalColour::kBlue));
}

TEST(FieldModel, BorderIsAClosedCounterClockwisePolygon) {
  FieldModel f;
  const auto& b = f.border_m();
  ASSERT_EQ(b.size(), 12u);
  double area2 = 0;
  for (size_t i = 0; i < b.size(); ++i) area2 += b[i].cross(b[(i + 1) % b.size()]);
  // Counter-clockwise and the area of the field less four bevel triangles
  // (the goal mouths close the polygon along the goal lines).
  EXPECT_NEAR(area2 / 2, 3.0 * 2.0 - 4 * 0.5 * 0.15 * 0.15, 1e-9);
}

}  // namespace
}  // namespace legged
