#include "robot/behaviour/planning/ir_step_away.h"

#include <cmath>
#include <limits>

#include "common/core/camera_geometry.h"
#include "robot/behaviour/planning/world_obstacles.h"

namespace legged::robot::behaviour::planning {
namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// The side that points from the body toward rel (body frame), 0 when dead ahead or behind.
int side_of(const Vec2& rel) { return rel.y > 1e-9 ? 1 : (rel.y < -1e-9 ? -1 : 0); }

}  // namespace

double border_range_m(const FieldModel& field, const Vec2& origin, double direction_rad) {
  const Vec2 dir = Vec2::from_polar(1.0, direction_rad);
  const std::vector<Vec2>& border = field.border_m();
  double nearest_m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < border.size(); ++i) {
    const Vec2& a = border[i];
    const Vec2 edge = border[(i + 1) % border.size()] - a;
    const double denom = dir.cross(edge);
    if (std::abs(denom) < 1e-12) continue;
    const Vec2 w = a - origin;
    const double t = w.cross(edge) / denom;  // along the ray
    const double s = w.cross(dir) / denom;   // along the edge
    if (t >= 0.0 && s >= 0.0 && s <= 1.0) nearest_m = std::min(nearest_m, t);
  }
  return nearest_m;
}

IrStepAway decide_ir_step_away(const FieldModel& field, const IrStepAwayInputs& in, const IrStepAwayParams& p) {
  IrStepAway out;
  const Pose2D& pose = in.pose_field;
  if (!std::isfinite(in.ir_range_m) || !std::isfinite(in.head_pan_rad) || !finite(pose.position()) ||
      !std::isfinite(pose.heading_rad)) {
    return out;
  }
  if (std::abs(in.head_pan_rad) > p.straight_ahead_rad || in.ir_range_m >= p.trigger_range_m) return out;
  const double ray_rad = pose.heading_rad + in.head_pan_rad;
  const Vec2 origin = pose.to_parent(in.ir_origin_body_m);
  if (in.ir_range_m > border_range_m(field, origin, ray_rad) - p.wall_tolerance_m) return out;

  out.active = true;
  const Vec2* near = nullptr;
  for (const Vec2& o : in.obstacles_m) {
    if (!finite(o)) continue;
    const double d = (o - pose.position()).norm();
    if (d <= p.near_obstacle_m && (!near || d < (*near - pose.position()).norm())) near = &o;
  }
  if (near) out.side = -side_of(pose.to_relative(*near));
  if (out.side == 0 && in.waypoint_m && finite(*in.waypoint_m)) out.side = side_of(pose.to_relative(*in.waypoint_m));
  if (out.side == 0) out.side = side_of(pose.to_relative(Vec2{}));
  if (out.side == 0) out.side = 1;
  return out;
}

IrStepAway decide_ir_step_away(const FieldModel& field, const BehaviourInputs& in, const HeadDef& head,
                               const WorldState& world, std::optional<Vec2> waypoint_m, const IrStepAwayParams& p) {
  IrStepAwayInputs v;
  v.ir_range_m = in.ir_range_m;
  v.head_pan_rad = in.joints.head_pan_rad;
  const Vec3 camera = head_camera_pose(head, in.joints.head_tilt_rad, in.joints.head_pan_rad).position_m;
  v.ir_origin_body_m = {camera.x, camera.y};
  v.pose_field = world.pose;
  v.obstacles_m = known_obstacles_m(world);
  v.waypoint_m = waypoint_m;
  return decide_ir_step_away(field, v, p);
}

WalkCommand ir_step_away_command(const IrStepAway& step, const skills::SkillContext& ctx, const IrStepAwayParams& p) {
  WalkCommand cmd = ctx.base_command();
  if (!step.active) return cmd;
  cmd.left_m_per_step = step.side * ctx.walk.max_left_m_per_step;
  cmd.forward_m_per_step = -p.back_m_per_step;
  return ctx.limit(cmd);
}

}  // namespace legged::robot::behaviour::planning
