#include "robot/behaviour/skills/get_behind_ball.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::skills {
namespace {

Vec2 unit_or(const Vec2& v, const Vec2& fallback) {
  const double n = v.norm();
  return n > 1e-9 ? v * (1.0 / n) : fallback;
}

}  // namespace

GetBehindBallPlan plan_get_behind_ball(const Vec2& ball_m, const Vec2& aim_m, double behind_m,
                                       double circle_radius_m, int circle_dir) {
  GetBehindBallPlan p;
  const Vec2 aim_dir = unit_or(aim_m - ball_m, Vec2{1.0, 0.0});
  p.target_point_m = ball_m - aim_dir * behind_m;
  // The robot seen from the ball, advanced round the circle.
  const Vec2 from_ball = unit_or(Vec2{} - ball_m, aim_dir * -1.0);
  const double dir = circle_dir >= 0 ? 1.0 : -1.0;
  p.circling_point_m = ball_m + from_ball.rotated(dir * kCircleLeadRad) * circle_radius_m;
  p.to_target = p.target_point_m.norm() <= p.circling_point_m.norm();
  // Going to T directly must not mean walking through the ball.
  if (p.to_target && distance_point_segment(ball_m, Vec2{}, p.target_point_m) < 0.6 * circle_radius_m &&
      p.target_point_m.norm() > ball_m.norm()) {
    p.to_target = false;
  }
  return p;
}

WalkCommand get_behind_ball(const Vec2& ball_m, const Vec2& aim_m, double behind_m, double circle_radius_m,
                            int circle_dir, const SkillContext& ctx) {
  const GetBehindBallPlan p = plan_get_behind_ball(ball_m, aim_m, behind_m, circle_radius_m, circle_dir);
  WalkCommand cmd = ctx.base_command();
  const Vec2 goal = p.to_target ? p.target_point_m : p.circling_point_m;
  const double d = goal.norm();
  const Vec2 dir = unit_or(goal, Vec2{});
  // Full speed toward the point; within a step of T, just the remaining way.
  const double speed = p.to_target ? std::min(d, ctx.walk.max_forward_m_per_step) : ctx.walk.max_forward_m_per_step;
  cmd.forward_m_per_step = dir.x * speed;
  cmd.left_m_per_step = dir.y * speed;
  cmd.turn_ccw_rad_per_step = ball_m.angle_rad();
  return ctx.limit(cmd);
}

int shortest_circle_dir(const Vec2& ball_m, const Vec2& aim_m) {
  // The robot on the left of the aim-ball line (seen from the ball looking
  // at the aim) reaches the point behind the ball sooner going round
  // counter-clockwise.
  const Vec2 aim_dir = aim_m - ball_m;
  const Vec2 robot_from_ball = Vec2{} - ball_m;
  return aim_dir.cross(robot_from_ball) >= 0.0 ? 1 : -1;
}

}  // namespace legged::robot::skills
