// The obstacle challenge's emergency rule (seed 9.2.4, "Problems"): "the
// robot would immediately step away from an obstacle if the Infrared sensor
// measured it as being too close".
//
// REQUIRES: the IR range (m, the head's range finder: no_target_m when it
//           sees nothing or looks down), the head pan (rad), the robot's
//           pose and the known obstacles (field frame), optionally the
//           planned waypoint; the field; IrStepAwayParams.
// PROVIDES: IrStepAway: active when the IR looks straight ahead (|pan| <=
//   straight_ahead_rad), reads closer than trigger_range_m, and reads at
//   least wall_tolerance_m short of where the field's border would be along
//   that ray from the believed pose (so the wall or a goal is not mistaken
//   for a robot). The side to step to (+1 left, -1 right): away from the
//   nearest known obstacle within near_obstacle_m; else toward the planned
//   waypoint; else toward the field's centre.
//   ir_step_away_command(): that sideways step as a WalkCommand (full
//   sideways speed, back_m_per_step backwards, no turn; legs only).
// The seed gives no threshold and no side rule: both are ours
// (docs/planning.md). Pure.
#pragma once

#include <optional>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::behaviour::planning {

struct IrStepAwayParams {
  double trigger_range_m = 0.25;       // IR closer than this: too close
  double straight_ahead_rad = 0.2618;  // |head pan| up to 15 degrees counts as straight ahead
  double wall_tolerance_m = 0.15;      // this much short of the border's expected range: not the border
  double near_obstacle_m = 0.70;       // a known obstacle this close decides the side
  double back_m_per_step = 0.0;        // step straight sideways, as the seed says
};

struct IrStepAwayInputs {
  double ir_range_m = 1.501;
  double head_pan_rad = 0.0;
  Vec2 ir_origin_body_m{0.16, 0.0};  // where the IR sits (the camera, in the snout), body frame
  Pose2D pose_field;
  std::vector<Vec2> obstacles_m;   // field frame, known ones only
  std::optional<Vec2> waypoint_m;  // field frame
};

struct IrStepAway {
  bool active = false;
  int side = 0;  // +1 step left, -1 step right, 0 inactive
};

// The range along a ray from origin to the field's border polygon (goal
// mouths as their goal line); infinity when it meets none (origin outside).
double border_range_m(const FieldModel& field, const Vec2& origin_m, double direction_rad);

IrStepAway decide_ir_step_away(const FieldModel& field, const IrStepAwayInputs& in, const IrStepAwayParams& p);

// The same from the robot's own inputs (IR, head joint readings), its head
// geometry (the IR's origin, as common/core/camera_geometry.h places the
// camera) and its world model (pose, known obstacles).
IrStepAway decide_ir_step_away(const FieldModel& field, const BehaviourInputs& in, const HeadDef& head,
                               const WorldState& world, std::optional<Vec2> waypoint_m, const IrStepAwayParams& p);

WalkCommand ir_step_away_command(const IrStepAway& step, const skills::SkillContext& ctx, const IrStepAwayParams& p);

}  // namespace legged::robot::behaviour::planning
