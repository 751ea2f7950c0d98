// The path planner's geometry (robot/behaviour/planning): polygons, hulls,
// tangents, clusters and the field margin.
#include <gtest/gtest.h>

#include <cmath>

#include "common/field/field_model.h"
#include "robot/behaviour/planning/convex_polygon.h"
#include "robot/behaviour/planning/field_margin.h"
#include "robot/behaviour/planning/obstacle_clusters.h"

namespace legged::robot::behaviour::planning {
namespace {

TEST(CircumscribedPolygon, ContainsTheCircleAndTouchesItAtEveryEdge) {
  const Vec2 c{0.3, -0.2};
  const ConvexPolygon poly = circumscribed_polygon(c, 0.3, 16);
  ASSERT_EQ(poly.size(), 16u);
  for (size_t i = 0; i < poly.size(); ++i) {
    EXPECT_NEAR((poly[i] - c).norm(), 0.3 / std::cos(kPi / 16), 1e-12);
    // The edge's closest point to the centre is exactly the radius away.
    EXPECT_NEAR(distance_point_segment(c, poly[i], poly[(i + 1) % 16]), 0.3, 1e-12);
    EXPECT_GT((poly[(i + 1) % 16] - poly[i]).cross(c - poly[i]), 0.0);  // counter-clockwise
  }
  EXPECT_TRUE(strictly_inside(poly, c + Vec2{0.299, 0.0}));
  EXPECT_FALSE(strictly_inside(poly, c + Vec2{0.0, 0.31}));
}

TEST(ConvexHull, DropsInteriorAndCollinearPointsAndRunsCounterClockwise) {
  const ConvexPolygon hull = convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}, {0.5, 0.5}, {0, 1}});
  ASSERT_EQ(hull.size(), 4u);
  double area2 = 0.0;
  for (size_t i = 0; i < hull.size(); ++i) area2 += hull[i].cross(hull[(i + 1) % hull.size()]);
  EXPECT_NEAR(area2, 8.0, 1e-12);  // twice the 2 x 2 square, positive: counter-clockwise
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
}

TEST(SegmentEnters, ThroughCountsButAlongAnEdgeOrTouchingAVertexDoesNot) {
  const ConvexPolygon sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(segment_enters(sq, {-1, 0.5}, {2, 0.5}));
  EXPECT_TRUE(segment_enters(sq, {0.5, 0.5}, {3, 3}));  // starts inside
  EXPECT_FALSE(segment_enters(sq, {-1, 0}, {2, 0}));    // along the bottom edge
  EXPECT_FALSE(segment_enters(sq, {-1, 1}, {1, -1}));   // meets the square only at the corner (0, 0)
  EXPECT_FALSE(segment_enters(sq, {-1, 2}, {2, 2}));
  EXPECT_NEAR(entry_parameter(sq, {-1, 0.5}, {2, 0.5}), 1.0 / 3.0, 1e-6);
}

TEST(TangentVertex, LeavingAndArrivingOnEachSideAndNoneFromInside) {
  const ConvexPolygon sq = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  // Walking +x from (-2, 0) and passing on the left (+y) of the square:
  // the path touches the top-left corner first and the top-right last.
  EXPECT_EQ(tangent_vertex(sq, {-2, 0}, Side::kLeft, true), 3);
  EXPECT_EQ(tangent_vertex(sq, {2, 0}, Side::kLeft, false), 2);
  EXPECT_EQ(tangent_vertex(sq, {-2, 0}, Side::kRight, true), 0);
  EXPECT_EQ(tangent_vertex(sq, {2, 0}, Side::kRight, false), 1);
  EXPECT_FALSE(tangent_vertex(sq, {0.1, 0.1}, Side::kLeft, true).has_value());
  // From a vertex, the path runs along the edge the side asks for.
  EXPECT_EQ(tangent_vertex(sq, {-0.5, 0.5}, Side::kLeft, true), 2);
}

TEST(PolygonsOverlap, SharedInteriorOnlyNotTouching) {
  const ConvexPolygon a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ConvexPolygon b = {{0.5, 0.5}, {2, 0.5}, {2, 2}, {0.5, 2}};
  const ConvexPolygon touching = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};
  const ConvexPolygon inner = {{0.2, 0.2}, {0.4, 0.2}, {0.4, 0.4}};
  EXPECT_TRUE(polygons_overlap(a, b));
  EXPECT_FALSE(polygons_overlap(a, touching));
  EXPECT_TRUE(polygons_overlap(a, inner));
  EXPECT_TRUE(polygons_overlap(inner, a));
}

TEST(ObstacleClusters, OverlappingCirclesJoinSeparateOnesDoNot) {
  const auto apart = cluster_obstacles({{0, 0}, {0.8, 0}}, 0.3);
  EXPECT_EQ(apart.size(), 2u);
  const auto joined = cluster_obstacles({{0, 0}, {0.5, 0}}, 0.3);
  ASSERT_EQ(joined.size(), 1u);
  EXPECT_EQ(joined[0].members.size(), 2u);
  for (const Vec2& c : {Vec2{0, 0}, Vec2{0.5, 0}}) {
    for (int k = 0; k < 32; ++k) {  // every member's circle inside the hull
      const Vec2 on_circle = c + Vec2::from_polar(0.2999, 2 * kPi * k / 32);
      EXPECT_TRUE(strictly_inside(joined[0].hull, on_circle));
    }
  }
  EXPECT_EQ(cluster_obstacles({{0, 0}, {0.55, 0}, {5, 5}}, 0.3).size(), 2u);
  // C's circle meets neither A's nor B's (0.675 m > 0.6 m apart), but its
  // polygon reaches into the hull of A and B: one cluster, no gap to plan through.
  EXPECT_EQ(cluster_obstacles({{0, 0}, {0.6, 0}, {0.3, 0.605}}, 0.3).size(), 1u);
  EXPECT_EQ(cluster_obstacles({{0, 0}, {0.6, 0}, {0.3, 0.7}}, 0.3).size(), 2u);
}

TEST(FieldMargin, DistanceToTheNearestBorderLine) {
  const FieldModel field;  // 3 x 2 m, corners cut by 0.15 m
  EXPECT_NEAR(distance_inside_field_m(field, {0, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance_inside_field_m(field, {0, 0.9}), 0.1, 1e-12);
  EXPECT_NEAR(distance_inside_field_m(field, {-1.3, 0}), 0.2, 1e-12);
  EXPECT_LT(distance_inside_field_m(field, {0, 1.1}), 0.0);
  // Near a corner the bevel is the nearest line: (0.2 + 0.2 - 0.15) / sqrt 2.
  EXPECT_NEAR(distance_inside_field_m(field, {1.3, 0.8}), 0.25 / std::sqrt(2.0), 1e-12);
  EXPECT_LT(distance_inside_field_m(field, {1.45, 0.95}), 0.0);
}

}  // namespace
}  // namespace legged::robot::behaviour::planning
