#include "robot/behaviour/skills/dribble_ball.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/kick_ball.h"

namespace legged::robot::skills {

const char* dribble_phase_name(DribblePhase p) {
  switch (p) {
    case DribblePhase::kIdle: return "idle";
    case DribblePhase::kApproach: return "approach";
    case DribblePhase::kBlind: return "blind";
    case DribblePhase::kBackUp: return "backup";
    case DribblePhase::kDone: return "done";
    case DribblePhase::kAborted: return "aborted";
  }
  return "idle";
}

void DribbleBall::start() {
  phase_ = DribblePhase::kApproach;
  counter_ = 0;
  was_knocked_ = false;
}

WalkCommand DribbleBall::step(const WorldState& world, const SkillSensors& sensors, const SkillContext& ctx) {
  WalkCommand cmd = ctx.base_command();
  const BallBelief& ball = world.ball;
  const double speed = ctx.params.approach_speed_fraction * ctx.walk.max_forward_m_per_step;

  if (phase_ == DribblePhase::kApproach) {
    if (ball.seen_now) {
      const double bearing = ball.relative_m.angle_rad();
      if (std::abs(bearing) > deg_to_rad(ctx.params.dribble_heading_deg)) {
        phase_ = DribblePhase::kAborted;
        return cmd;
      }
      cmd.forward_m_per_step = speed;
      cmd.turn_ccw_rad_per_step = bearing;
      cmd.mouth_rad = kDribbleMouthRad;
      add_track_ball(ball.relative_m, sensors, ctx, &cmd);
      return ctx.limit(cmd);
    }
    phase_ = DribblePhase::kBlind;
    counter_ = ctx.params.dribble_blind_ticks;
  }

  if (phase_ == DribblePhase::kBlind) {
    const bool knocked = sensors.mouth_load >= kMouthFeelLoad || sensors.chin_switch;
    if (knocked && !was_knocked_) {
      counter_ = std::min(counter_ + ctx.params.dribble_knock_ticks, 2 * ctx.params.dribble_blind_ticks);
    }
    was_knocked_ = knocked;
    if (counter_ > 0) {
      --counter_;
      cmd.forward_m_per_step = speed;
      cmd.mouth_rad = kDribbleMouthRad;
      cmd.head_tilt_rad = kClearTiltRad;
      return ctx.limit(cmd);
    }
    if (ball.seen_now) {
      phase_ = DribblePhase::kDone;
      return cmd;
    }
    phase_ = DribblePhase::kBackUp;
    counter_ = kBackUpSteps * ctx.ticks_per_step();
  }

  if (phase_ == DribblePhase::kBackUp) {
    if (ball.seen_now || counter_ <= 0) {
      phase_ = DribblePhase::kDone;
      return cmd;
    }
    --counter_;
    cmd.forward_m_per_step = -0.5 * ctx.walk.max_forward_m_per_step;
    cmd.head_tilt_rad = -0.6;
    return ctx.limit(cmd);
  }
  return cmd;
}

}  // namespace legged::robot::skills
