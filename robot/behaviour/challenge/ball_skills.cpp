// REACHOUT, TOUCHCHEST, CHINWALK, SHOOT (contract in challenge_skills.h).
#include <algorithm>
#include <cmath>

#include "robot/behaviour/challenge/skill_steps.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/kick_ball.h"

namespace legged::robot::challenge::detail {
namespace {

bool ball_felt(const skills::SkillSensors& s) { return s.chin_switch || s.mouth_load >= kBallFeltLoad; }

}  // namespace

SkillStep reach_out(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  s.walk = in.ctx->base_command();
  s.walk.walk_type = skills::kLowStanceWalkType;
  if (in.world->ball.known) skills::add_track_ball(in.world->ball.relative_m, in.sensors, *in.ctx, &s.walk);
  if (m->ticks + 1 >= kReachOutTicks) s.result = SkillResult::kDone;
  return s;
}

SkillStep touch_chest(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  const WorldState& w = *in.world;
  s.walk = in.ctx->base_command();
  s.walk.walk_type = skills::kLowStanceWalkType;
  s.walk.forward_m_per_step = kCreepFraction * in.ctx->walk.max_forward_m_per_step;
  s.walk.head_tilt_rad = kChinClearTiltRad;
  if (w.ball.seen_now) {
    const Vec2 b = w.ball.relative_m;
    if (m->unseen_ticks > 0 && (b.norm() > kLostTouchM || std::abs(b.angle_rad()) > kPi / 4.0)) {
      s.result = SkillResult::kFailed;
      return s;
    }
    m->unseen_ticks = 0;
    s.walk.turn_ccw_rad_per_step = b.angle_rad();
    s.walk.head_pan_rad = std::clamp(b.angle_rad(), in.ctx->head.pan_min_rad, in.ctx->head.pan_max_rad);
  } else {
    ++m->unseen_ticks;
  }
  if (m->unseen_ticks >= kTouchSteps * in.ctx->ticks_per_step()) {
    s.walk.head_tilt_rad = in.ctx->head.tilt_min_rad;  // head down: the ball against the chest
    s.walk.head_pan_rad = 0.0;
    s.result = SkillResult::kDone;
  } else if ((m->ticks + 1) * kTickS >= kTouchTimeoutS) {
    s.result = SkillResult::kFailed;
  }
  return s;
}

SkillStep chin_walk(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  const WorldState& w = *in.world;
  const ChallengeParams& p = *in.params;
  s.walk = in.ctx->base_command();
  s.walk.head_tilt_rad = in.ctx->head.tilt_min_rad;
  s.walk.mouth_rad = kChinMouthRad;
  // Localise first when lost, as GAINCONFIDENCE (the ball held, standing).
  if (w.pose_confidence < p.low_confidence && !w.target_goal.seen_now && m->look_ticks * kTickS < kGainTimeoutS) {
    ++m->look_ticks;
    pan_sweep(m->look_ticks, in.ctx->head.pan_max_rad, 0.0, &s.walk);
    return s;
  }
  if (ball_felt(in.sensors)) {
    m->unfelt_ticks = 0;
  } else if (++m->unfelt_ticks > in.ctx->ticks_per_step()) {
    s.result = SkillResult::kFailed;
    return s;
  }
  const double aim_bearing = in.aim_m.angle_rad();
  const bool lined_up = std::abs(aim_bearing) <= deg_to_rad(p.shoot_aim_deg);
  const bool in_range = in.aim_m.norm() <= p.shoot_range_m || w.pose_team.x_m >= p.shoot_from_x_m;
  if (lined_up && in_range) {
    s.result = SkillResult::kDone;
    return s;
  }
  s.walk.turn_ccw_rad_per_step = std::clamp(aim_bearing, -kChinTurnRad, kChinTurnRad);
  // Slower while turning hard, so the ball stays between the legs.
  const double turn_share = std::abs(s.walk.turn_ccw_rad_per_step) / kChinTurnRad;
  s.walk.forward_m_per_step = kChinWalkFraction * in.ctx->walk.max_forward_m_per_step * (1.0 - 0.5 * turn_share);
  return s;
}

SkillStep shoot(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  s.walk = in.ctx->base_command();
  s.walk.walk_type = WalkType::kKick;
  s.walk.head_tilt_rad = in.ctx->head.tilt_min_rad;
  if (m->ticks + 1 >= skills::kKickTicks) s.result = SkillResult::kDone;
  return s;
}

}  // namespace legged::robot::challenge::detail
