// The path planner (seed 9.2.4) on constructed layouts: direct when clear,
// the side of least deviation, overlapping circles, the edge margin and
// degenerate or bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "common/field/field_model.h"
#include "robot/behaviour/planning/field_margin.h"
#include "robot/behaviour/planning/obstacle_clusters.h"
#include "robot/behaviour/planning/path_planner.h"

namespace legged::robot::behaviour::planning {
namespace {

const FieldModel kField;      // 3 x 2 m
const PlannerParams kParams;  // 0.30 m clearance, 0.20 m margin

double min_clearance_m(const std::vector<Vec2>& path, const std::vector<Vec2>& obstacles) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    for (const Vec2& o : obstacles) d = std::min(d, distance_point_segment(o, path[s], path[s + 1]));
  }
  return d;
}

bool same_path(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  }
  return true;
}

const CandidatePath& candidate_with(const PlanReport& r, std::vector<Side> sides) {
  for (const CandidatePath& c : r.candidates) {
    if (c.sides == sides) return c;
  }
  ADD_FAILURE() << "no candidate with those sides";
  return r.candidates.front();
}

TEST(PathPlanner, DirectWhenNoCircleIsMet) {
  const PathPlan none = plan_path(kField, {-1, 0}, {1, 0.2}, {}, kParams);
  EXPECT_TRUE(none.found);
  EXPECT_TRUE(none.direct);
  EXPECT_DOUBLE_EQ(none.waypoint_m.x, 1.0);
  EXPECT_DOUBLE_EQ(none.waypoint_m.y, 0.2);
  EXPECT_DOUBLE_EQ(none.deviation_m, 0.0);
  // An obstacle 1 cm further than the clearance from the line: still direct.
  const PathPlan beside = plan_path(kField, {-1, 0}, {1, 0}, {{0, 0.31}}, kParams);
  EXPECT_TRUE(beside.direct);
  // 1 cm closer than the clearance: not.
  const PathPlan close = plan_path(kField, {-1, 0}, {1, 0}, {{0, 0.29}}, kParams);
  EXPECT_FALSE(close.direct);
  EXPECT_TRUE(close.found);
}

TEST(PathPlanner, PassesOnTheSideOfLeastDeviation) {
  // The obstacle sits just right of the line: going left is shorter.
  const PlanReport r = plan_path_report(kField, {-1, 0}, {1, 0}, {{0, -0.1}}, kParams);
  ASSERT_TRUE(r.plan.found);
  EXPECT_FALSE(r.plan.direct);
  ASSERT_EQ(r.candidates.size(), 2u);
  const CandidatePath& left = candidate_with(r, {Side::kLeft});
  const CandidatePath& right = candidate_with(r, {Side::kRight});
  ASSERT_EQ(left.rejection, Rejection::kNone);
  ASSERT_EQ(right.rejection, Rejection::kNone);
  EXPECT_LT(left.deviation_m, right.deviation_m);
  EXPECT_LT(left.deviation_rad, right.deviation_rad);
  EXPECT_TRUE(same_path(r.plan.path_m, left.path_m));
  EXPECT_EQ(r.plan.sides, left.sides);
  EXPECT_DOUBLE_EQ(r.plan.deviation_m, left.deviation_m);
  EXPECT_GT(r.plan.waypoint_m.y, 0.0);
  EXPECT_GT(r.plan.deviation_m, 0.0);
  EXPECT_GE(min_clearance_m(r.plan.path_m, {{0, -0.1}}), 0.3 - 1e-9);
  // Mirrored: obstacle left of the line, the robot goes right.
  const PathPlan m = plan_path(kField, {-1, 0}, {1, 0}, {{0, 0.1}}, kParams);
  EXPECT_LT(m.waypoint_m.y, 0.0);
  EXPECT_NEAR(m.deviation_m, r.plan.deviation_m, 1e-9);
}

TEST(PathPlanner, TheWaypointIsTheFirstBendTangentToTheObstaclePolygon) {
  const PathPlan p = plan_path(kField, {-1, 0}, {1, 0}, {{0, -0.1}}, kParams);
  ASSERT_GE(p.path_m.size(), 3u);
  EXPECT_EQ(p.waypoint_m.x, p.path_m[1].x);
  EXPECT_EQ(p.waypoint_m.y, p.path_m[1].y);
  // A bend is a vertex of the 16-gon round the circle.
  EXPECT_NEAR((p.waypoint_m - Vec2{0, -0.1}).norm(), polygon_vertex_radius_m(0.3), 1e-9);
  EXPECT_EQ(p.path_m.front().x, -1.0);
  EXPECT_EQ(p.path_m.back().x, 1.0);
}

TEST(PathPlanner, ChoosingByHeadingPicksTheLeastFirstLegDeviation) {
  PlannerParams by_heading = kParams;
  by_heading.choose_by_heading = true;
  const std::vector<Vec2> obstacles = {{-0.2, 0.05}, {0.5, -0.15}};
  const PlanReport r = plan_path_report(kField, {-1.2, 0}, {1.2, 0}, obstacles, by_heading);
  ASSERT_TRUE(r.plan.found);
  for (const CandidatePath& c : r.candidates) {
    if (c.rejection == Rejection::kNone) {
      EXPECT_LE(r.plan.deviation_rad, c.deviation_rad + 1e-12);
    }
  }
  const PlanReport by_length = plan_path_report(kField, {-1.2, 0}, {1.2, 0}, obstacles, kParams);
  for (const CandidatePath& c : by_length.candidates) {
    if (c.rejection == Rejection::kNone) {
      EXPECT_LE(by_length.plan.deviation_m, c.deviation_m + 1e-12);
    }
  }
}

TEST(PathPlanner, TwoObstaclesGiveFourCandidatesAndTheBestValidOneWins) {
  // Figure 20's situation: one on the halfway line, one on the penalty line.
  const std::vector<Vec2> obstacles = {{0.0, 0.0}, {0.85, 0.1}};
  const PlanReport r = plan_path_report(kField, {-1.2, -0.1}, {1.1, 0.0}, obstacles, kParams);
  ASSERT_TRUE(r.plan.found);
  EXPECT_FALSE(r.plan.direct);
  ASSERT_EQ(r.candidates.size(), 4u);
  int valid = 0;
  for (const CandidatePath& c : r.candidates) {
    if (c.rejection != Rejection::kNone) continue;
    ++valid;
    EXPECT_LE(r.plan.deviation_m, c.deviation_m + 1e-12);
    EXPECT_GE(min_clearance_m(c.path_m, obstacles), 0.3 - 1e-9);
  }
  EXPECT_GE(valid, 2);
  EXPECT_GE(min_clearance_m(r.plan.path_m, obstacles), 0.3 - 1e-9);
}

TEST(PathPlanner, OverlappingCirclesBlockTheGapBetweenThem) {
  // 0.5 m apart: their 0.3 m circles intersect.
  const std::vector<Vec2> obstacles = {{0, 0.25}, {0, -0.25}};
  const PlanReport r = plan_path_report(kField, {-1, 0}, {1, 0}, obstacles, kParams);
  ASSERT_TRUE(r.plan.found);
  ASSERT_EQ(r.candidates.size(), 4u);
  EXPECT_EQ(candidate_with(r, {Side::kRight, Side::kLeft}).rejection, Rejection::kBetweenOverlapping);
  EXPECT_EQ(candidate_with(r, {Side::kLeft, Side::kRight}).rejection, Rejection::kBetweenOverlapping);
  EXPECT_EQ(candidate_with(r, {Side::kLeft, Side::kLeft}).rejection, Rejection::kNone);
  EXPECT_EQ(candidate_with(r, {Side::kRight, Side::kRight}).rejection, Rejection::kNone);
  // Round the outside of both: every bend on one side, beyond both centres.
  const double side = r.plan.waypoint_m.y > 0 ? 1.0 : -1.0;
  for (size_t v = 1; v + 1 < r.plan.path_m.size(); ++v) EXPECT_GT(side * r.plan.path_m[v].y, 0.25);
  EXPECT_GE(min_clearance_m(r.plan.path_m, obstacles), 0.3 - 1e-9);
}

TEST(PathPlanner, SeparateCirclesLeaveTheGapOpen) {
  // 0.8 m apart: a 0.2 m gap between the circles, at y in [0, 0.2].
  const std::vector<Vec2> obstacles = {{0, 0.5}, {0, -0.3}};
  const PlanReport r = plan_path_report(kField, {-1, 0.3}, {1, 0.3}, obstacles, kParams);
  ASSERT_TRUE(r.plan.found);
  const CandidatePath& between = candidate_with(r, {Side::kRight, Side::kLeft});
  EXPECT_EQ(between.rejection, Rejection::kNone);
  EXPECT_TRUE(same_path(r.plan.path_m, between.path_m));
  EXPECT_GT(r.plan.waypoint_m.y, 0.0);
  EXPECT_LT(r.plan.waypoint_m.y, 0.2 + 1e-9);
}

TEST(PathPlanner, NoPathWithinTheEdgeMargin) {
  // Passing left (+y) of this obstacle would be shorter but runs within
  // 0.2 m of the side wall at y = 1.
  const std::vector<Vec2> obstacles = {{0, 0.65}};
  const PlanReport r = plan_path_report(kField, {-1, 0.75}, {1, 0.75}, obstacles, kParams);
  ASSERT_TRUE(r.plan.found);
  const CandidatePath& left = candidate_with(r, {Side::kLeft});
  const CandidatePath& right = candidate_with(r, {Side::kRight});
  EXPECT_EQ(left.rejection, Rejection::kEdgeMargin);
  EXPECT_LT(left.deviation_m, right.deviation_m);
  EXPECT_EQ(right.rejection, Rejection::kNone);
  EXPECT_LT(r.plan.waypoint_m.y, 0.65);
  for (size_t v = 1; v + 1 < r.plan.path_m.size(); ++v) {
    EXPECT_GE(distance_inside_field_m(kField, r.plan.path_m[v]), 0.2 - 1e-9);
  }
  // A wider margin closes both ways round an obstacle in the middle of a
  // narrow field: nothing found, the robot told to stay.
  PlannerParams wide = kParams;
  wide.edge_margin_m = 0.75;
  const PathPlan none = plan_path(kField, {-1, 0}, {1, 0}, {{0, 0}}, wide);
  EXPECT_FALSE(none.found);
  EXPECT_FALSE(none.problem.empty());
  EXPECT_EQ(none.waypoint_m.x, -1.0);
  EXPECT_EQ(none.waypoint_m.y, 0.0);
}

TEST(PathPlanner, FromEqualToIsDirectAndGoesNowhere) {
  const PathPlan p = plan_path(kField, {0.4, 0.2}, {0.4, 0.2}, {{0, 0}}, kParams);
  EXPECT_TRUE(p.found);
  EXPECT_TRUE(p.direct);
  EXPECT_DOUBLE_EQ(p.waypoint_m.x, 0.4);
  EXPECT_DOUBLE_EQ(p.deviation_m, 0.0);
}

TEST(PathPlanner, ADestinationOnAnObstacleIsMovedJustOutsideItsCircle) {
  const Vec2 o{0.5, 0.0};
  const PathPlan on = plan_path(kField, {-1, 0}, o, {o}, kParams);
  ASSERT_TRUE(on.found);
  EXPECT_TRUE(on.goal_moved);
  // Straight at the obstacle: the moved goal is on the robot's side of it.
  EXPECT_NEAR(on.goal_m.x, o.x - polygon_vertex_radius_m(0.3), 1e-5);
  EXPECT_NEAR(on.goal_m.y, 0.0, 1e-9);
  EXPECT_TRUE(on.direct);
  EXPECT_GE(min_clearance_m(on.path_m, {o}), 0.3 - 1e-9);
  // Off centre: pushed out along the line from the obstacle's centre.
  const PathPlan off = plan_path(kField, {-1, 0}, {0.4, 0.1}, {o}, kParams);
  ASSERT_TRUE(off.found);
  EXPECT_TRUE(off.goal_moved);
  EXPECT_NEAR((off.goal_m - o).norm(), polygon_vertex_radius_m(0.3), 1e-5);
  EXPECT_NEAR((off.goal_m - o).angle_rad(), 3 * kPi / 4, 1e-9);
  // Between two overlapping circles: pushed straight out of the nearer one
  // the point lands in the other; the nearest free point round it is taken.
  const std::vector<Vec2> pair = {{0.4, 0.0}, {0.6, 0.0}};
  const PathPlan between = plan_path(kField, {-1, 0}, {0.5, 0.0}, pair, kParams);
  ASSERT_TRUE(between.found);
  EXPECT_TRUE(between.goal_moved);
  for (const Vec2& centre : pair) EXPECT_GE((between.goal_m - centre).norm(), 0.3);
  EXPECT_GE(min_clearance_m(between.path_m, pair), 0.3 - 1e-9);
  // At the centre of a ring of three more: every point round it is inside
  // the ring's hull. Not found, and said so.
  const std::vector<Vec2> ring = {{0.5, 0.0}, {1.0, 0.0}, {0.25, 0.433}, {0.25, -0.433}};
  const PathPlan boxed = plan_path(kField, {-1, 0}, {0.5, 0.0}, ring, kParams);
  EXPECT_FALSE(boxed.found);
  EXPECT_TRUE(boxed.goal_moved);
  EXPECT_NE(boxed.problem.find("to_m"), std::string::npos);
}

TEST(PathPlanner, ARobotInsideACircleStepsStraightOut) {
  const PathPlan p = plan_path(kField, {0.1, 0.05}, {1, 0}, {{0, 0}}, kParams);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.escaping);
  EXPECT_FALSE(p.direct);
  EXPECT_NEAR(p.waypoint_m.norm(), polygon_vertex_radius_m(0.3) + kParams.escape_margin_m, 1e-9);
  EXPECT_NEAR(p.waypoint_m.angle_rad(), std::atan2(0.05, 0.1), 1e-9);  // away from the centre
  // Right on the centre: out to the left of the way to the goal.
  const PathPlan c = plan_path(kField, {0, 0}, {1, 0}, {{0, 0}}, kParams);
  EXPECT_TRUE(c.escaping);
  EXPECT_NEAR(c.waypoint_m.x, 0.0, 1e-9);
  EXPECT_GT(c.waypoint_m.y, 0.3);
}

TEST(PathPlanner, BadInputIsRefusedNotCrashedOn) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto refused = [](const PathPlan& p) {
    EXPECT_FALSE(p.found);
    EXPECT_FALSE(p.direct);
    EXPECT_FALSE(p.problem.empty());
    EXPECT_TRUE(std::isfinite(p.waypoint_m.x) && std::isfinite(p.waypoint_m.y));
  };
  refused(plan_path(kField, {nan, 0}, {1, 0}, {}, kParams));
  refused(plan_path(kField, {0, 0}, {1, inf}, {}, kParams));
  refused(plan_path(kField, {0, 0}, {1, 0}, {{0.5, nan}}, kParams));
  const PathPlan nan_from = plan_path(kField, {nan, nan}, {1, 0}, {}, kParams);
  EXPECT_EQ(nan_from.waypoint_m.x, 0.0);
  const PathPlan nan_to = plan_path(kField, {0.3, 0.2}, {nan, 0}, {}, kParams);
  EXPECT_EQ(nan_to.waypoint_m.x, 0.3);  // stay where you are
  EXPECT_NE(nan_to.problem.find("to_m"), std::string::npos);
  for (double bad : {nan, inf, 0.0, -0.3}) {
    PlannerParams p = kParams;
    p.clearance_m = bad;
    refused(plan_path(kField, {0, 0}, {1, 0}, {}, p));
    EXPECT_TRUE(planner_params_problem(p).has_value());
  }
  PlannerParams p = kParams;
  p.edge_margin_m = -0.1;
  refused(plan_path(kField, {0, 0}, {1, 0}, {}, p));
  p = kParams;
  p.escape_margin_m = nan;
  refused(plan_path(kField, {0, 0}, {1, 0}, {}, p));
  EXPECT_FALSE(planner_params_problem(kParams).has_value());
  // More obstacles than the planner enumerates sides for.
  const std::vector<Vec2> many(kMaxPlannedObstacles + 1, Vec2{0.5, 0.5});
  refused(plan_path(kField, {0, 0}, {1, 0}, many, kParams));
}

TEST(PathPlanner, PreferredSidesAreKeptUnlessAnotherWayIsShorterByMoreThanTheMargin) {
  const std::vector<Vec2> ahead = {{0, 0}};
  EXPECT_LT(plan_path(kField, {-1, 0}, {1, 0}, ahead, kParams, {Side::kRight}).waypoint_m.y, 0.0);
  EXPECT_GT(plan_path(kField, {-1, 0}, {1, 0}, ahead, kParams, {Side::kLeft}).waypoint_m.y, 0.0);
  // Slightly right of the line: going left is shorter by `gain`.
  const std::vector<Vec2> right_of_line = {{0, -0.1}};
  const PlanReport r = plan_path_report(kField, {-1, 0}, {1, 0}, right_of_line, kParams);
  const double gain = candidate_with(r, {Side::kRight}).deviation_m - candidate_with(r, {Side::kLeft}).deviation_m;
  ASSERT_GT(gain, 0.0);
  PlannerParams keep = kParams;
  keep.keep_sides_within_m = gain + 0.01;
  EXPECT_EQ(plan_path(kField, {-1, 0}, {1, 0}, right_of_line, keep, {Side::kRight}).sides,
            std::vector<Side>{Side::kRight});
  keep.keep_sides_within_m = gain - 0.01;
  EXPECT_EQ(plan_path(kField, {-1, 0}, {1, 0}, right_of_line, keep, {Side::kRight}).sides,
            std::vector<Side>{Side::kLeft});
  // A preferred way that the rules removed is not taken; a preference of
  // the wrong size is no preference.
  const PathPlan walled = plan_path(kField, {-1, 0.75}, {1, 0.75}, {{0, 0.65}}, kParams, {Side::kLeft});
  EXPECT_EQ(walled.sides, std::vector<Side>{Side::kRight});
  EXPECT_EQ(plan_path(kField, {-1, 0}, {1, 0}, right_of_line, keep, {Side::kRight, Side::kRight}).sides,
            std::vector<Side>{Side::kLeft});
  keep.keep_sides_within_m = -1.0;
  EXPECT_FALSE(plan_path(kField, {-1, 0}, {1, 0}, right_of_line, keep).found);
}

TEST(PathPlanner, RejectionNamesAreDistinct) {
  std::set<std::string> names;
  for (Rejection r : {Rejection::kNone, Rejection::kBetweenOverlapping, Rejection::kEdgeMargin,
                      Rejection::kEntersCircle, Rejection::kNoWayRound}) {
    const std::string name = rejection_name(r);
    EXPECT_NE(name, "?");
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 5u);
}

}  // namespace
}  // namespace legged::robot::behaviour::planning
