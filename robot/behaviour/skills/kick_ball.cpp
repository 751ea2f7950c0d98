#include "robot/behaviour/skills/kick_ball.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::skills {

const char* kick_phase_name(KickPhase p) {
  switch (p) {
    case KickPhase::kIdle: return "idle";
    case KickPhase::kApproach: return "approach";
    case KickPhase::kTrap: return "trap";
    case KickPhase::kAlign: return "align";
    case KickPhase::kKick: return "kick";
    case KickPhase::kDone: return "done";
    case KickPhase::kAborted: return "aborted";
  }
  return "idle";
}

bool can_kick(const WorldState& world, const Vec2& aim_m, const SkillContext& ctx) {
  if (!ctx.params.kick_enabled || !world.ball.seen_now) return false;
  const Vec2 ball = world.ball.relative_m;
  const double bearing = ball.angle_rad();
  if (ball.norm() > ctx.params.kick_range_m) return false;
  if (std::abs(bearing) > deg_to_rad(ctx.params.kick_heading_deg)) return false;
  return std::abs(normalize_angle_rad((aim_m - ball).angle_rad() - bearing)) <= deg_to_rad(ctx.params.kick_aim_deg);
}

void KickBall::start() {
  phase_ = KickPhase::kApproach;
  phase_ticks_ = 0;
  align_steps_ = 0;
  last_seen_distance_m_ = 1e9;
}

WalkCommand KickBall::step(const WorldState& world, const SkillSensors& sensors, const Vec2& aim_m,
                           const SkillContext& ctx) {
  WalkCommand cmd = ctx.base_command();
  const BallBelief& ball = world.ball;
  const bool felt = sensors.mouth_load >= kMouthFeelLoad;
  ++phase_ticks_;
  auto enter = [this](KickPhase p) {
    phase_ = p;
    phase_ticks_ = 0;
  };

  if (phase_ == KickPhase::kApproach) {
    if (ball.seen_now) {
      const double bearing = ball.relative_m.angle_rad();
      if (std::abs(bearing) > deg_to_rad(ctx.params.kick_heading_deg)) {
        enter(KickPhase::kAborted);
        return cmd;
      }
      last_seen_distance_m_ = ball.relative_m.norm();
      // The last kSlowRangeM before the chest at kFinalSpeedFraction, so the
      // ball is trapped rather than bounced off the chest.
      const double chest_m = ctx.body_half_length_m + ctx.ball_radius_m;
      const double to_chest_m = std::max(0.0, ball.relative_m.x - chest_m);
      const double f = std::min(1.0, to_chest_m / kSlowRangeM);
      const double fraction = kFinalSpeedFraction + f * (ctx.params.approach_speed_fraction - kFinalSpeedFraction);
      cmd.forward_m_per_step = std::min(fraction, ctx.params.approach_speed_fraction) * ctx.walk.max_forward_m_per_step;
      cmd.turn_ccw_rad_per_step = bearing;
      const HeadTarget aim = head_angles_for(ball.relative_m, ctx.ball_radius_m, ctx.head);
      cmd.head_pan_rad = aim.pan_rad;
      cmd.head_tilt_rad = kClearTiltRad;
      return ctx.limit(cmd);
    }
    if (last_seen_distance_m_ > kTrapRangeM && !felt) {
      enter(KickPhase::kAborted);
      return cmd;
    }
    enter(KickPhase::kTrap);
  }

  if (phase_ == KickPhase::kTrap || phase_ == KickPhase::kAlign) {
    cmd.walk_type = kLowStanceWalkType;
    cmd.head_tilt_rad = ctx.head.tilt_min_rad;
    cmd.head_pan_rad = 0.0;
    cmd.mouth_rad = 0.0;
    // The ball sweeps through the image while the head goes down: only a
    // sighting with the head down over the ball means it got away.
    const bool head_down = sensors.head_tilt_rad <= ctx.head.tilt_min_rad + kHeadDownToleranceRad;
    if (ball.seen_now && head_down) {
      enter(KickPhase::kAborted);
      return ctx.limit(cmd);
    }
  }

  if (phase_ == KickPhase::kTrap) {
    const double chest_m = ctx.body_half_length_m + ctx.ball_radius_m + kChestGapM;
    const double ahead_m = ball.relative_m.x - chest_m;
    // Creep on until the mouth feels the ball (the remembered position may
    // lag a ball nudged ahead by the chest).
    if (!felt) {
      cmd.forward_m_per_step =
          std::max(std::min(ahead_m, 0.5 * ctx.walk.max_forward_m_per_step), kCreepFraction * ctx.walk.max_forward_m_per_step);
    }
    if (phase_ticks_ >= 2 * ctx.ticks_per_step() || (felt && phase_ticks_ >= 2)) {
      if (!felt) {
        enter(KickPhase::kAborted);
        return ctx.limit(cmd);
      }
      enter(KickPhase::kAlign);
    } else {
      return ctx.limit(cmd);
    }
  }

  if (phase_ == KickPhase::kAlign) {
    if (!felt) {
      enter(KickPhase::kAborted);
      return ctx.limit(cmd);
    }
    const double off = aim_m.angle_rad();
    const bool turning = phase_ticks_ > 0 && phase_ticks_ <= ctx.ticks_per_step();
    if (!turning) {
      if (align_steps_ >= ctx.params.kick_align_steps || std::abs(off) <= kAlignedRad) {
        enter(KickPhase::kKick);
      } else {
        ++align_steps_;
        phase_ticks_ = 1;
      }
    }
    if (phase_ == KickPhase::kAlign) {
      cmd.turn_ccw_rad_per_step = std::clamp(off, -kAlignTurnRad, kAlignTurnRad);
      return ctx.limit(cmd);
    }
  }

  if (phase_ == KickPhase::kKick) {
    cmd.walk_type = WalkType::kKick;
    cmd.head_tilt_rad = ctx.head.tilt_min_rad;
    cmd.head_pan_rad = 0.0;
    if (phase_ticks_ >= kKickTicks) enter(KickPhase::kDone);
    return ctx.limit(cmd);
  }
  return cmd;
}

}  // namespace legged::robot::skills
