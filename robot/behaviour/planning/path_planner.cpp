#include "robot/behaviour/planning/path_planner.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/planning/field_margin.h"
#include "robot/behaviour/planning/obstacle_clusters.h"
#include "robot/behaviour/planning/path_wrap.h"

namespace legged::robot::behaviour::planning {
namespace {

// A path this much inside a circle still counts as clear: rounding, not
// a real incursion (the hulls keep candidates out of the circles exactly).
constexpr double kClearanceTolM = 1e-7;

bool finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

Vec2 unit_or(const Vec2& v, const Vec2& fallback) {
  const double n = v.norm();
  return n > kGeometryEpsM ? v * (1.0 / n) : fallback;
}

PathPlan not_found(const Vec2& from, std::string problem) {
  PathPlan plan;
  plan.found = false;
  plan.direct = false;
  plan.waypoint_m = finite(from) ? from : Vec2{};
  plan.goal_m = plan.waypoint_m;
  plan.problem = std::move(problem);
  return plan;
}

bool segment_clear(const Vec2& a, const Vec2& b, const std::vector<Vec2>& obstacles, double clearance_m) {
  for (const Vec2& o : obstacles) {
    if (distance_point_segment(o, a, b) < clearance_m - kClearanceTolM) return false;
  }
  return true;
}

bool inside_any(const Vec2& p, const std::vector<Vec2>& obstacles, const std::vector<ObstacleCluster>& clusters,
                double clearance_m) {
  for (const Vec2& o : obstacles) {
    if ((p - o).norm() < clearance_m - kClearanceTolM) return true;
  }
  for (const ObstacleCluster& c : clusters) {
    if (strictly_inside(c.hull, p)) return true;
  }
  return false;
}

const Vec2& nearest(const Vec2& p, const std::vector<Vec2>& points) {
  size_t best = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - p).norm() < (points[best] - p).norm()) best = i;
  }
  return points[best];
}

// Whether segments a-b and c-d cross at a point interior to both.
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = (b - a).cross(c - a), d2 = (b - a).cross(d - a);
  const double d3 = (d - c).cross(a - c), d4 = (d - c).cross(b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double first_leg_deviation_rad(const std::vector<Vec2>& path, const Vec2& goal) {
  if (path.size() < 2) return 0.0;
  const Vec2 first = path[1] - path[0], straight = goal - path[0];
  if (first.norm() < kGeometryEpsM || straight.norm() < kGeometryEpsM) return 0.0;
  return std::abs(normalize_angle_rad(first.angle_rad() - straight.angle_rad()));
}

// Where to go instead of a destination inside a circle: straight out from
// the nearest obstacle's centre to just beyond its polygon; if that point is
// in another circle or nearer the edge than the margin (or than the
// destination itself was), the nearest such point round that polygon that
// is not. Empty when there is none.
std::optional<Vec2> moved_goal(const FieldModel& field, const Vec2& from, const Vec2& to,
                               const std::vector<Vec2>& obstacles, const std::vector<ObstacleCluster>& clusters,
                               const PlannerParams& p) {
  const Vec2& o = nearest(to, obstacles);
  const double radius_m = polygon_vertex_radius_m(p.clearance_m) + 1e-6;
  const double keep_inside_m = std::min(p.edge_margin_m, distance_inside_field_m(field, to));
  auto usable = [&](const Vec2& g) {
    return !inside_any(g, obstacles, clusters, p.clearance_m) && distance_inside_field_m(field, g) >= keep_inside_m;
  };
  const Vec2 radial = o + unit_or(to - o, unit_or(from - o, Vec2{0.0, 1.0})) * radius_m;
  if (usable(radial)) return radial;
  constexpr int kTries = 64;
  std::optional<Vec2> best;
  for (int k = 0; k < kTries; ++k) {
    const Vec2 g = o + Vec2::from_polar(radius_m, 2.0 * kPi * k / kTries);
    if (usable(g) && (!best || (g - to).norm() < (*best - to).norm())) best = g;
  }
  return best;
}

// Checks the seed's removal rules on a wrapped candidate.
Rejection judge(const FieldModel& field, const std::vector<Vec2>& path, const std::vector<Vec2>& obstacles,
                const PlannerParams& p) {
  if (path.empty()) return Rejection::kNoWayRound;
  const double overlap_m = 2.0 * p.clearance_m;
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    for (size_t i = 0; i < obstacles.size(); ++i) {
      for (size_t j = i + 1; j < obstacles.size(); ++j) {
        if ((obstacles[i] - obstacles[j]).norm() < overlap_m &&
            segments_cross(path[s], path[s + 1], obstacles[i], obstacles[j])) {
          return Rejection::kBetweenOverlapping;
        }
      }
    }
  }
  // The field shrunk by the margin is convex: bends inside it keep every
  // leg between them inside it (field_margin.h).
  for (size_t v = 1; v + 1 < path.size(); ++v) {
    if (distance_inside_field_m(field, path[v]) < p.edge_margin_m - kClearanceTolM) return Rejection::kEdgeMargin;
  }
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    if (!segment_clear(path[s], path[s + 1], obstacles, p.clearance_m)) return Rejection::kEntersCircle;
  }
  return Rejection::kNone;
}

CandidatePath candidate_for(const FieldModel& field, const Vec2& from, const Vec2& goal,
                            const std::vector<Vec2>& obstacles, const std::vector<ObstacleCluster>& clusters,
                            unsigned side_bits, const PlannerParams& p) {
  CandidatePath c;
  for (size_t i = 0; i < obstacles.size(); ++i) c.sides.push_back((side_bits >> i) & 1u ? Side::kRight : Side::kLeft);
  // A cluster is passed on one side: members asked to be passed on
  // different sides means a path between obstacles whose circles meet.
  std::vector<Side> cluster_sides;
  for (const ObstacleCluster& cl : clusters) {
    const Side s = c.sides[cl.members.front()];
    for (int m : cl.members) {
      if (c.sides[m] != s) {
        c.rejection = Rejection::kBetweenOverlapping;
        return c;
      }
    }
    cluster_sides.push_back(s);
  }
  c.path_m = wrap_path(from, goal, clusters, obstacles, cluster_sides);
  c.rejection = judge(field, c.path_m, obstacles, p);
  if (!c.path_m.empty()) {
    c.deviation_m = path_length_m(c.path_m) - (goal - from).norm();
    c.deviation_rad = first_leg_deviation_rad(c.path_m, goal);
  }
  return c;
}

std::optional<std::string> input_problem(const Vec2& from, const Vec2& to, const std::vector<Vec2>& obstacles,
                                         const PlannerParams& p) {
  if (const auto problem = planner_params_problem(p)) return "params: " + *problem;
  if (!finite(from)) return std::string("from_m: not a finite position");
  if (!finite(to)) return std::string("to_m: not a finite position");
  for (const Vec2& o : obstacles) {
    if (!finite(o)) return std::string("obstacles_m: not a finite position");
  }
  if (obstacles.size() > static_cast<size_t>(kMaxPlannedObstacles)) {
    return "obstacles_m: more than " + std::to_string(kMaxPlannedObstacles) + " obstacles";
  }
  return std::nullopt;
}

// The surviving candidate of least deviation; the first of equals; null
// when none survived. A surviving preferred candidate is kept unless the
// best is shorter by more than keep_sides_within_m.
const CandidatePath* least_deviation(const std::vector<CandidatePath>& candidates, const PlannerParams& p,
                                     const std::vector<Side>& preferred_sides) {
  const CandidatePath* best = nullptr;
  const CandidatePath* preferred = nullptr;
  auto score = [&p](const CandidatePath& c) { return p.choose_by_heading ? c.deviation_rad : c.deviation_m; };
  for (const CandidatePath& c : candidates) {
    if (c.rejection != Rejection::kNone) continue;
    if (!best || score(c) < score(*best)) best = &c;
    if (!preferred && !preferred_sides.empty() && c.sides == preferred_sides) preferred = &c;
  }
  if (preferred && preferred->deviation_m <= best->deviation_m + p.keep_sides_within_m) return preferred;
  return best;
}

}  // namespace

const char* rejection_name(Rejection r) {
  switch (r) {
    case Rejection::kNone:
      return "none";
    case Rejection::kBetweenOverlapping:
      return "between overlapping circles";
    case Rejection::kEdgeMargin:
      return "within the edge margin";
    case Rejection::kEntersCircle:
      return "enters a circle";
    case Rejection::kNoWayRound:
      return "no way round";
  }
  return "?";
}

std::optional<std::string> planner_params_problem(const PlannerParams& p) {
  if (!std::isfinite(p.clearance_m) || p.clearance_m <= 0.0) return "clearance_m: must be a finite number > 0";
  if (!std::isfinite(p.edge_margin_m) || p.edge_margin_m < 0.0) return "edge_margin_m: must be a finite number >= 0";
  if (!std::isfinite(p.escape_margin_m) || p.escape_margin_m < 0.0) {
    return "escape_margin_m: must be a finite number >= 0";
  }
  if (!std::isfinite(p.keep_sides_within_m) || p.keep_sides_within_m < 0.0) {
    return "keep_sides_within_m: must be a finite number >= 0";
  }
  return std::nullopt;
}

PlanReport plan_path_report(const FieldModel& field, Vec2 from, Vec2 to, const std::vector<Vec2>& obstacles,
                            const PlannerParams& p, const std::vector<Side>& preferred_sides) {
  PlanReport report;
  if (const auto problem = input_problem(from, to, obstacles, p)) {
    report.plan = not_found(from, *problem);
    return report;
  }

  const std::vector<ObstacleCluster> clusters = cluster_obstacles(obstacles, p.clearance_m);
  const double vertex_radius_m = polygon_vertex_radius_m(p.clearance_m);
  PathPlan& plan = report.plan;

  // A destination inside a circle cannot be reached clear of it: aim at the
  // nearest point just outside instead.
  Vec2 goal = to;
  if (inside_any(goal, obstacles, clusters, p.clearance_m)) {
    plan.goal_moved = true;
    const std::optional<Vec2> moved = moved_goal(field, from, to, obstacles, clusters, p);
    if (!moved) {
      report.plan = not_found(from, "to_m: inside the obstacles' circles with no free point beside it");
      report.plan.goal_moved = true;
      return report;
    }
    goal = *moved;
  }
  plan.goal_m = goal;

  if (segment_clear(from, goal, obstacles, p.clearance_m)) {
    plan.direct = true;
    plan.waypoint_m = goal;
    plan.path_m = {from, goal};
    return report;
  }
  plan.direct = false;

  if (inside_any(from, obstacles, clusters, p.clearance_m)) {
    const Vec2& o = nearest(from, obstacles);
    const Vec2 left_of_goal = unit_or(goal - from, Vec2{1.0, 0.0}).rotated(kPi / 2);
    const Vec2 out = unit_or(from - o, left_of_goal);
    plan.escaping = true;
    plan.waypoint_m = o + out * (vertex_radius_m + p.escape_margin_m);
    plan.path_m = {from, plan.waypoint_m};
    plan.deviation_rad = first_leg_deviation_rad(plan.path_m, goal);
    return report;
  }

  const unsigned combinations = 1u << obstacles.size();
  report.candidates.reserve(combinations);
  for (unsigned bits = 0; bits < combinations; ++bits) {
    report.candidates.push_back(candidate_for(field, from, goal, obstacles, clusters, bits, p));
  }
  const CandidatePath* best = least_deviation(report.candidates, p, preferred_sides);
  if (!best) {
    const bool moved = plan.goal_moved;
    plan = not_found(from, "no candidate path: every way round is blocked or within the edge margin");
    plan.goal_moved = moved;
    return report;
  }
  plan.found = true;
  plan.path_m = best->path_m;
  plan.sides = best->sides;
  plan.waypoint_m = best->path_m[1];
  plan.deviation_m = best->deviation_m;
  plan.deviation_rad = best->deviation_rad;
  return report;
}

PathPlan plan_path(const FieldModel& field, Vec2 from_m, Vec2 to_m, const std::vector<Vec2>& obstacles_m,
                   const PlannerParams& p) {
  return plan_path_report(field, from_m, to_m, obstacles_m, p).plan;
}

PathPlan plan_path(const FieldModel& field, Vec2 from_m, Vec2 to_m, const std::vector<Vec2>& obstacles_m,
                   const PlannerParams& p, const std::vector<Side>& preferred_sides) {
  return plan_path_report(field, from_m, to_m, obstacles_m, p, preferred_sides).plan;
}

}  // namespace legged::robot::behaviour::planning
