// Turns a PathPlan into the next walking step, in PWalk's terms (the
// WalkCommand every skill produces, robot/behaviour/skills/skill_context.h).
//
// REQUIRES: the robot's pose (field frame, the frame the plan was made in),
//           the plan, the SkillContext (the team's walk limits), options.
// PROVIDES: a WalkCommand, legs only (the caller adds the head):
//   - forward/left along the waypoint's direction in the body frame; on a
//     bend (more path after the waypoint) the step is the largest the
//     ellipse of per-step maxima allows in that direction (as the seed's
//     POSDEFENSE maximises its steps "using elliptical equations"); on the
//     last leg, or stepping out of a circle, the step is at most the
//     remaining distance, so the robot stops on the point;
//   - the turn faces the waypoint (or options.face_heading_rad), clamped to
//     the walk's turn limit;
//   - no plan (found == false) or a non-finite pose: zero motion.
// Pure; re-evaluated every tick with a fresh plan.
#pragma once

#include <optional>

#include "common/core/geometry.h"
#include "robot/behaviour/planning/path_planner.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"

namespace legged::robot::behaviour::planning {

struct StepTowardOptions {
  std::optional<double> face_heading_rad;  // field frame; empty: face the waypoint
  double arrived_within_m = 0.02;          // closer than this: no step, no turn toward it
};

WalkCommand step_toward(const Pose2D& pose_field, const PathPlan& plan, const skills::SkillContext& ctx,
                        const StepTowardOptions& options = {});

}  // namespace legged::robot::behaviour::planning
