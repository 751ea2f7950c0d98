#include "robot/behaviour/skills/bunt_ball.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::skills {

void add_track_ball(const Vec2& ball_m, const SkillSensors& sensors, const SkillContext& ctx, WalkCommand* cmd) {
  const HeadTarget t = track_ball(ball_m, ctx.ball_radius_m, ctx.head, sensors.head_tilt_rad, sensors.head_pan_rad);
  cmd->head_type = t.head_type;
  cmd->head_tilt_rad = t.tilt_rad;
  cmd->head_pan_rad = t.pan_rad;
}

WalkCommand bunt_ball(const Vec2& ball_m, const Vec2& aim_m, const SkillSensors& sensors, const SkillContext& ctx) {
  WalkCommand cmd = ctx.base_command();
  const double ball_bearing = ball_m.angle_rad();
  // The target's heading from the robot, measured from the ball's (the seed's
  // "heading of the target" for a ball ahead).
  const double aim_bearing = normalize_angle_rad(aim_m.angle_rad() - ball_bearing);
  cmd.forward_m_per_step = ctx.walk.max_forward_m_per_step * std::clamp(std::cos(ball_bearing), 0.0, 1.0);
  cmd.turn_ccw_rad_per_step = ball_bearing;
  const double quarter_turns = std::clamp(aim_bearing / (kPi / 2.0), -1.0, 1.0);
  cmd.left_m_per_step = -ctx.params.bunt_side_gain * ctx.walk.max_left_m_per_step * quarter_turns;
  add_track_ball(ball_m, sensors, ctx, &cmd);
  return ctx.limit(cmd);
}

}  // namespace legged::robot::skills
