#include "robot/behaviour/planning/path_step.h"

#include <cmath>

namespace legged::robot::behaviour::planning {

WalkCommand step_toward(const Pose2D& pose, const PathPlan& plan, const skills::SkillContext& ctx,
                        const StepTowardOptions& options) {
  WalkCommand cmd = ctx.base_command();
  const bool pose_ok = std::isfinite(pose.x_m) && std::isfinite(pose.y_m) && std::isfinite(pose.heading_rad);
  if (!plan.found || !pose_ok || !std::isfinite(plan.waypoint_m.x) || !std::isfinite(plan.waypoint_m.y)) return cmd;

  const Vec2 rel = pose.to_relative(plan.waypoint_m);
  const double distance_m = rel.norm();
  const bool stop_on_point = plan.escaping || plan.path_m.size() <= 2;
  if (distance_m >= options.arrived_within_m) {
    const Vec2 dir = rel * (1.0 / distance_m);
    // limit() scales a step outside the ellipse of maxima back onto it, so
    // asking for more than either maximum gives the largest step along dir.
    const double ask_m = stop_on_point ? distance_m : ctx.walk.max_forward_m_per_step + ctx.walk.max_left_m_per_step;
    cmd.forward_m_per_step = dir.x * ask_m;
    cmd.left_m_per_step = dir.y * ask_m;
  }
  if (options.face_heading_rad && std::isfinite(*options.face_heading_rad)) {
    cmd.turn_ccw_rad_per_step = normalize_angle_rad(*options.face_heading_rad - pose.heading_rad);
  } else if (distance_m >= options.arrived_within_m) {
    cmd.turn_ccw_rad_per_step = rel.angle_rad();
  }
  return ctx.limit(cmd);
}

}  // namespace legged::robot::behaviour::planning
