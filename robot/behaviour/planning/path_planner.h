// The obstacle challenge's path planner (seed 9.2.4, "Path planning").
//
// REQUIRES: the field, the robot's position and the destination, and the
//           known obstacles (0 .. kMaxPlannedObstacles), all in the field
//           frame in metres; PlannerParams. Any input may be bad: nothing
//           here crashes or loops on NaN, infinities or nonsense params.
// PROVIDES: a PathPlan whose waypoint_m is the next point to walk to:
//   1. a circle of radius clearance_m (the seed's X cm) about each obstacle;
//   2. the segment from the robot to the destination;
//   3. if it meets no circle: the direct path (waypoint = destination);
//   4. else the candidate paths: each passes every obstacle on a chosen side
//      (left or right), so two obstacles give the seed's four; removed are
//      the paths between two obstacles whose circles intersect, and those
//      that take the robot within edge_margin_m of the field edge; of the
//      rest the one that deviates least from the direct path wins (extra
//      length walked, or the heading deviation of its first leg when
//      choose_by_heading).
//   A candidate bends only where it must: round the polygon of 16 sides
//   that contains each circle (hulls of overlapping ones), tangent to it.
//   Ours where the seed is silent (docs/planning.md): a robot already
//   inside a circle steps straight out of it first (escaping); a
//   destination inside a circle is moved to just outside it, radially or
//   to the nearest point round it that is free and inside the margin
//   (goal_moved); no candidate left, or bad input: found = false, the
//   waypoint is the robot's own position and `problem` says why.
// Pure and deterministic; the robot re-plans every tick from where it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/behaviour/planning/convex_polygon.h"

namespace legged::robot::behaviour::planning {

// Candidates are 2^n for n obstacles; the seed has two, a few more are fine.
constexpr int kMaxPlannedObstacles = 4;

struct PlannerParams {
  double clearance_m = 0.30;       // the seed's X cm: radius kept from an obstacle's centre
  double edge_margin_m = 0.20;     // candidate paths stay this far inside the field edge
  bool choose_by_heading = false;  // least first-leg heading deviation instead of least extra length
  double escape_margin_m = 0.05;   // how far beyond the circle an escaping robot aims
  // With preferred sides given (usually the last plan's `sides`): the
  // candidate passing the obstacles on those sides wins unless another is
  // shorter by more than this, so a noisy map does not flip the way round
  // every tick.
  double keep_sides_within_m = 0.10;
};

struct PathPlan {
  Vec2 waypoint_m;         // field frame: walk here next
  bool direct = true;      // the straight path to the destination is clear
  double deviation_m = 0;  // extra length over the straight line (0 when direct)
  bool found = true;       // false: no path (or bad input), waypoint = robot position
  // Added beyond the interface the challenge was promised:
  double deviation_rad = 0;  // first leg's heading away from the straight line, >= 0
  std::vector<Vec2> path_m;  // robot position, bends..., destination (empty when not found)
  std::vector<Side> sides;   // per obstacle, the side the chosen path passes it (empty unless it went round)
  Vec2 goal_m;               // the destination planned to (moved when goal_moved)
  bool goal_moved = false;   // the destination was inside a circle
  bool escaping = false;     // the robot was inside a circle: waypoint steps out of it
  std::string problem;       // why not found, for logs and errors
};

// Why a candidate was removed.
enum class Rejection { kNone, kBetweenOverlapping, kEdgeMargin, kEntersCircle, kNoWayRound };
const char* rejection_name(Rejection r);

struct CandidatePath {
  std::vector<Side> sides;   // per obstacle, in the order given
  std::vector<Vec2> path_m;  // empty when no way round
  double deviation_m = 0;
  double deviation_rad = 0;
  Rejection rejection = Rejection::kNone;
};

struct PlanReport {
  PathPlan plan;
  std::vector<CandidatePath> candidates;  // empty when direct, escaping or refused
};

// The plan and every candidate considered (for tests, logs and viewers).
// preferred_sides: one per obstacle, or empty (none preferred; a size that
// does not match the obstacles prefers nothing either).
PlanReport plan_path_report(const FieldModel& field, Vec2 from_m, Vec2 to_m, const std::vector<Vec2>& obstacles_m,
                            const PlannerParams& p, const std::vector<Side>& preferred_sides = {});

PathPlan plan_path(const FieldModel& field, Vec2 from_m, Vec2 to_m, const std::vector<Vec2>& obstacles_m,
                   const PlannerParams& p);
PathPlan plan_path(const FieldModel& field, Vec2 from_m, Vec2 to_m, const std::vector<Vec2>& obstacles_m,
                   const PlannerParams& p, const std::vector<Side>& preferred_sides);

// What is wrong with params (non-finite, clearance not > 0, a margin < 0),
// as "<key>: <what>"; empty when they are usable.
std::optional<std::string> planner_params_problem(const PlannerParams& p);

}  // namespace legged::robot::behaviour::planning
