#include "robot/behaviour/challenge/obstacle_avoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "robot/behaviour/planning/ir_step_away.h"
#include "robot/behaviour/planning/path_planner.h"
#include "robot/behaviour/planning/path_step.h"
#include "robot/behaviour/planning/world_obstacles.h"

namespace legged::robot::challenge {

namespace planning = behaviour::planning;

double obstacle_clearance_m(const Vec2& destination_m, const std::vector<Vec2>& obstacles_m) {
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const Vec2& o : obstacles_m) nearest_m = std::min(nearest_m, (o - destination_m).norm());
  if (!std::isfinite(nearest_m)) return kMaxObstacleClearanceM;
  return std::clamp(nearest_m - kDestinationRoomM, kMinObstacleClearanceM, kMaxObstacleClearanceM);
}

void avoid_obstacles(ChallengeSkill ran, const WorldState& world, const BehaviourInputs& in, const SkillInputs& si,
                     const FieldModel& field, const skills::SkillContext& ctx, BehaviourOutput* out) {
  const std::vector<Vec2> obstacles = planning::known_obstacles_m(world);
  std::optional<Vec2> destination;
  if (ran == ChallengeSkill::kGoBehind && world.ball.known) {
    const Vec2 ball = world.ball.field_m;
    const Vec2 line_up = world.pose.to_parent(si.line_up_m);
    const Vec2 dir = line_up - ball;
    const double n = dir.norm();
    if (n > 1e-6) destination = ball - dir * (ctx.params.behind_ball_m / n);
  } else if (ran == ChallengeSkill::kPosDefense && si.defence_m.norm() >= kArrivedM) {
    destination = world.pose.to_parent(si.defence_m);
  }
  std::optional<planning::PathPlan> plan;
  if (destination && !obstacles.empty()) {
    planning::PlannerParams params;
    params.clearance_m = obstacle_clearance_m(*destination, obstacles);
    plan = planning::plan_path(field, world.pose.position(), *destination, obstacles, params);
  }

  const planning::IrStepAwayParams ir;
  const planning::IrStepAway step = planning::decide_ir_step_away(
      field, in, ctx.head, world, plan && plan->found ? std::optional<Vec2>(plan->waypoint_m) : std::nullopt, ir);
  const WalkCommand head = out->walk;
  if (step.active) {
    out->walk = planning::ir_step_away_command(step, ctx, ir);
  } else if (plan && plan->found && !plan->direct) {
    planning::StepTowardOptions options;
    if (world.ball.known) options.face_heading_rad = (world.ball.field_m - world.pose.position()).angle_rad();
    out->walk = planning::step_toward(world.pose, *plan, ctx, options);
  } else {
    return;
  }
  out->walk.head_type = head.head_type;
  out->walk.head_tilt_rad = head.head_tilt_rad;
  out->walk.head_pan_rad = head.head_pan_rad;
  out->walk.mouth_rad = head.mouth_rad;
  out->walk = ctx.limit(out->walk);
  if (step.active) {
    out->skill = Skill::kChallengeIrStepAway;
    out->skill_step.clear();
  } else {
    out->planned = true;
  }
}

}  // namespace legged::robot::challenge
