// Keeping a Forward out of its own penalty region while a teammate holds it.
//
// The rules allow one defender in the region in front of each goal (seed
// 1.2.2); the referee penalises every later one for 30 s the moment its
// centre is inside (referee/rules/referee_core.h), and the Goalie that
// comes back to its region after clearing is the later one if a Forward
// got there first. The seed's Forwards had no such rule; with team
// messages a Forward knows where its teammates are, so it keeps out.
//
// REQUIRES: the robot's id, the tick's BehaviourInputs (GameState for
//           penalties, teammates' reports), the field, whether the robot
//           attacks the yellow goal; for the fence the team-frame pose and
//           the walk command the role chose.
// PROVIDES:
//   - teammate_holds_own_penalty_region(): a teammate's report at most
//     team::kReportStaleTicks old says it is the Goalie or puts it inside
//     the own penalty region, and the GameState does not list it as
//     penalised. No reports (teamcomm off): false.
//   - own_penalty_fence_box(): the own penalty region (team frame) grown by
//     margin_m on its open sides (upfield and both sides).
//   - fence_walk(): the command unchanged while the robot's next step stays
//     outside the box; near it, the part of the step toward the box is cut
//     so the step ends on its boundary; inside it, the robot walks straight
//     out through the nearer open side at full speed. Turn and head are
//     kept. Pure.
#pragma once

#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"

namespace legged::robot::roles {

bool teammate_holds_own_penalty_region(RobotId self, const BehaviourInputs& in, const FieldModel& field,
                                       bool attacks_yellow);

struct FenceBox {
  double max_x_m = 0.0;   // team frame: the region's upfield edge plus the margin
  double half_y_m = 0.0;  // half its width plus the margin
  bool contains(const Vec2& team_m) const;
};

FenceBox own_penalty_fence_box(const FieldModel& field, double margin_m);

WalkCommand fence_walk(const Pose2D& pose_team, const FenceBox& box, WalkCommand cmd,
                       const skills::SkillContext& ctx);

}  // namespace legged::robot::roles
