#include "robot/behaviour/challenge/challenge_skills.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/challenge/skill_steps.h"

namespace legged::robot::challenge {

double line_up_error_rad(const Vec2& ball_m, const Vec2& aim_m) {
  return normalize_angle_rad((aim_m - ball_m).angle_rad() - ball_m.angle_rad());
}

bool is_aligned(const Vec2& ball_m, const Vec2& aim_m, const ChallengeParams& params) {
  const double tol = deg_to_rad(params.aligned_deg);
  return std::abs(line_up_error_rad(ball_m, aim_m)) <= tol && std::abs(ball_m.angle_rad()) <= tol;
}

WalkCommand walk_along(const Vec2& to_m, double face_rad, const skills::SkillContext& ctx) {
  WalkCommand cmd = ctx.base_command();
  const double fx = std::max(ctx.walk.max_forward_m_per_step, 1e-6);
  const double ly = std::max(ctx.walk.max_left_m_per_step, 1e-6);
  const double d = to_m.norm();
  if (d > 1e-6) {
    // The largest step along to_m inside the ellipse (x/fx)^2 + (y/ly)^2 <= 1.
    const double ux = to_m.x / d, uy = to_m.y / d;
    const double reach = 1.0 / std::sqrt((ux / fx) * (ux / fx) + (uy / ly) * (uy / ly));
    const double step = std::min(reach, d);
    cmd.forward_m_per_step = ux * step;
    cmd.left_m_per_step = uy * step;
  }
  cmd.turn_ccw_rad_per_step = face_rad;
  return ctx.limit(cmd);
}

SkillStep step_skill(ChallengeSkill skill, const SkillInputs& in, SkillMemory* memory) {
  SkillStep s;
  switch (skill) {
    case ChallengeSkill::kPosDefense:
      s = detail::pos_defense(in, memory);
      break;
    case ChallengeSkill::kFindBu:
      s = detail::find_backing_up(in, memory);
      break;
    case ChallengeSkill::kFindTurn:
      s = detail::find_turning(in, memory);
      break;
    case ChallengeSkill::kGainConfidence:
      s = detail::gain_confidence(in, memory);
      break;
    case ChallengeSkill::kReachOut:
      s = detail::reach_out(in, memory);
      break;
    case ChallengeSkill::kTouchChest:
      s = detail::touch_chest(in, memory);
      break;
    case ChallengeSkill::kChinWalk:
      s = detail::chin_walk(in, memory);
      break;
    case ChallengeSkill::kShoot:
      s = detail::shoot(in, memory);
      break;
    case ChallengeSkill::kAlign:
      s = detail::align(in, memory);
      break;
    case ChallengeSkill::kGoSide:
      s = detail::go_side(in, memory);
      break;
    case ChallengeSkill::kGoBehind:
      s = detail::go_behind(in, memory);
      break;
  }
  ++memory->ticks;
  s.walk = in.ctx->limit(s.walk);
  return s;
}

namespace detail {

void pan_sweep(int ticks, double amplitude_rad, double tilt_rad, WalkCommand* cmd) {
  const int period = 2 * kPanSweepTicks;
  const int phase = ticks % period;
  const double t = phase < kPanSweepTicks ? static_cast<double>(phase) / kPanSweepTicks
                                          : 2.0 - static_cast<double>(phase) / kPanSweepTicks;
  cmd->head_type = HeadType::kAbsolute;
  cmd->head_pan_rad = amplitude_rad * (2.0 * t - 1.0);
  cmd->head_tilt_rad = tilt_rad;
}

}  // namespace detail
}  // namespace legged::robot::challenge
