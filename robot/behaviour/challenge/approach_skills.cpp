// ALIGN, GOSIDE, GOBEHIND (contract in challenge_skills.h).
#include <algorithm>
#include <cmath>

#include "robot/behaviour/challenge/skill_steps.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/get_behind_ball.h"

namespace legged::robot::challenge::detail {
namespace {

constexpr double kAlignFullSideRad = 0.4;  // line-up error that gets a full sideways step
constexpr double kAlignRangeGain = 1.0;    // forward per metre of distance error

}  // namespace

SkillStep align(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  const Vec2 b = in.world->ball.relative_m;
  const double err = line_up_error_rad(b, in.line_up_m);
  s.walk = in.ctx->base_command();
  // Stepping right (negative left) swings the robot-ball line
  // counter-clockwise about the ball, which shrinks a positive error.
  // While the step is saturated the way round is kept: near 180 degrees the
  // error's sign flips with every wobble of the belief, and a robot taking
  // it afresh each tick steps left and right and never gets round.
  if (m->align_dir == 0 || std::abs(err) < kAlignFullSideRad) m->align_dir = err >= 0.0 ? +1 : -1;
  const double side = std::abs(err) < kAlignFullSideRad ? err / kAlignFullSideRad : m->align_dir;
  s.walk.left_m_per_step = -side * in.ctx->walk.max_left_m_per_step;
  s.walk.forward_m_per_step = kAlignRangeGain * (b.norm() - kAlignDistanceM);
  s.walk.turn_ccw_rad_per_step = b.angle_rad();
  skills::add_track_ball(b, in.sensors, *in.ctx, &s.walk);
  if (is_aligned(b, in.line_up_m, *in.params)) s.result = SkillResult::kDone;
  return s;
}

SkillStep go_side(const SkillInputs& in, SkillMemory*) {
  SkillStep s;
  const WorldState& w = *in.world;
  const FieldModel& f = *in.field;
  const Vec2 ball_team = w.ball_team_m;
  // Pass on the robot's side, unless the ball is near a side wall.
  double side = w.pose_team.y_m >= ball_team.y ? 1.0 : -1.0;
  if (std::abs(ball_team.y) > f.half_width_m() - kSideM) side = ball_team.y > 0.0 ? -1.0 : 1.0;
  const Vec2 point_team{ball_team.x - 0.5 * kSideM, ball_team.y + side * kSideM};
  const Vec2 point = w.pose_team.to_relative(point_team);
  s.walk = walk_along(point, w.ball.relative_m.angle_rad(), *in.ctx);
  skills::add_track_ball(w.ball.relative_m, in.sensors, *in.ctx, &s.walk);
  if (point.norm() < kArrivedM) s.result = SkillResult::kDone;
  return s;
}

SkillStep go_behind(const SkillInputs& in, SkillMemory*) {
  SkillStep s;
  const Vec2 b = in.world->ball.relative_m;
  const BehaviourDef& p = in.ctx->params;
  s.walk = skills::get_behind_ball(b, in.line_up_m, p.behind_ball_m, p.circle_radius_m,
                                   skills::shortest_circle_dir(b, in.line_up_m), *in.ctx);
  skills::add_track_ball(b, in.sensors, *in.ctx, &s.walk);
  return s;
}

}  // namespace legged::robot::challenge::detail
