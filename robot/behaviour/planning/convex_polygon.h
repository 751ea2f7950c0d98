// Convex polygons for the path planner (robot/behaviour/planning): the
// planning shape of an obstacle's clearance circle, hulls of overlapping
// obstacles, and the three questions the planner asks of them.
//
// REQUIRES: finite points in metres (any planar frame; the planner uses the
//           field frame). A ConvexPolygon's vertices are counter-clockwise,
//           at least three, no three collinear (convex_hull() and
//           circumscribed_polygon() guarantee that).
// PROVIDES:
//   - circumscribed_polygon(): a regular polygon that CONTAINS a circle, so
//     a path that keeps out of the polygon keeps out of the circle;
//   - convex_hull();
//   - strictly_inside(): a point deeper than kGeometryEpsM inside;
//   - segment_enters(): whether a segment passes through the interior
//     (touching a vertex or running along an edge does not count, which
//     is what lets a path hug the polygon);
//   - tangent_vertex(): the vertex a path leaving (or reaching) a point
//     wraps the polygon by, on a given side.
// Pure functions; no allocation beyond the returned vectors.
#pragma once

#include <optional>
#include <vector>

#include "common/core/geometry.h"

namespace legged::robot::behaviour::planning {

// Tolerance of the geometry tests (metres): far below any clearance, far
// above the rounding error of field-sized coordinates.
constexpr double kGeometryEpsM = 1e-9;

using ConvexPolygon = std::vector<Vec2>;

// Which way a path goes round an obstacle, as the walker sees it: kLeft
// passes to the left of the obstacle (the obstacle on the walker's right,
// the path turning clockwise round it), kRight the mirror image.
enum class Side { kLeft, kRight };

// The regular polygon of `sides` vertices circumscribing the circle of
// radius_m about centre_m (its edges touch the circle; its vertices lie at
// radius_m / cos(pi / sides)). sides >= 3, radius_m > 0.
ConvexPolygon circumscribed_polygon(const Vec2& centre_m, double radius_m, int sides);

// The convex hull, counter-clockwise, collinear points dropped. Fewer than
// three distinct non-collinear points give fewer than three vertices.
ConvexPolygon convex_hull(std::vector<Vec2> points_m);

bool strictly_inside(const ConvexPolygon& poly, const Vec2& p_m);

// Whether the segment a-b has a stretch strictly inside the polygon.
bool segment_enters(const ConvexPolygon& poly, const Vec2& a_m, const Vec2& b_m);
// The parameter t in [0, 1] along a-b where it first enters the interior
// (only meaningful when segment_enters()).
double entry_parameter(const ConvexPolygon& poly, const Vec2& a_m, const Vec2& b_m);

// Whether two convex polygons share interior points.
bool polygons_overlap(const ConvexPolygon& a, const ConvexPolygon& b);

// The index of the vertex where a straight path from p_m first touches the
// polygon when passing it on `side` (leaving == true), or where a straight
// path arriving at p_m last leaves it (leaving == false). Of collinear
// candidates the one nearest p_m. Empty when p_m is strictly inside.
std::optional<int> tangent_vertex(const ConvexPolygon& poly, const Vec2& p_m, Side side, bool leaving);

}  // namespace legged::robot::behaviour::planning
