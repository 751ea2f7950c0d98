// POSDEFENSE, FINDBU, FINDTURN, GAINCONFIDENCE (contract in challenge_skills.h).
#include <algorithm>
#include <cmath>

#include "robot/behaviour/challenge/skill_steps.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::challenge::detail {
namespace {

constexpr double kSearchTiltRad = -0.35;  // FINDBU's sweep: the ball rolled beside the robot
constexpr double kWalkTiltRad = -0.10;    // POSDEFENSE's: the ball far off and the beacons in view
constexpr double kBeaconTiltRad = 0.0;
constexpr double kBallFreshS =
    3.0;  // a ball seen this lately is watched at the position    // level: beacons stand on the border

bool seen(const SkillInputs& in) { return in.world->ball.seen_now; }

}  // namespace

SkillStep pos_defense(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  const WorldState& w = *in.world;
  const bool ball_fresh = w.ball.known && w.ball.age_s < kBallFreshS;
  const double face = ball_fresh ? w.ball.relative_m.angle_rad() : w.target_goal.bearing_rad();
  if (in.defence_m.norm() >= kArrivedM) {
    s.walk = walk_along(in.defence_m, face, *in.ctx);
    pan_sweep(m->ticks, kPanSweepRad, kWalkTiltRad, &s.walk);
    return s;
  }
  // There: watch the ball if it was seen lately (the shooter waiting for
  // the pass), else turn on the spot looking round (as the Forward's
  // defensive position, seed 8.1.2).
  s.walk = in.ctx->base_command();
  s.result = SkillResult::kDone;
  if (ball_fresh) {
    s.walk.turn_ccw_rad_per_step = face;
    skills::add_track_ball(w.ball.relative_m, in.sensors, *in.ctx, &s.walk);
  } else {
    s.walk.turn_ccw_rad_per_step = 0.5 * in.ctx->walk.max_turn_rad_per_step;
    pan_sweep(m->ticks, kPanSweepRad, kWalkTiltRad, &s.walk);
  }
  return s;
}

SkillStep find_backing_up(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  if (seen(in)) {
    s.walk = in.ctx->base_command();
    s.result = SkillResult::kFailed;  // found: the tree takes over
    return s;
  }
  s.walk = in.ctx->base_command();
  s.walk.forward_m_per_step = -in.ctx->walk.max_forward_m_per_step;
  pan_sweep(m->ticks, 2.0 * kPanSweepRad, kSearchTiltRad, &s.walk);
  // A robot confined to the front half stops at its halfway line: backing
  // over it would only send it home (the overriding rule) before FINDTURN.
  const bool at_own_line = in.params->half == HalfConfinement::kFront && in.world->pose_team.x_m <= 0.0;
  if (at_own_line || m->ticks + 1 >= kFindBackSteps * in.ctx->ticks_per_step()) s.result = SkillResult::kDone;
  return s;
}

SkillStep find_turning(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  s.walk = in.ctx->base_command();
  if (seen(in)) {
    s.result = SkillResult::kFailed;  // found
    return s;
  }
  const WorldState& w = *in.world;
  if (m->turn_dir == 0) {
    // The side the world model believes the ball to be on, else the goal's.
    const double side = w.ball.known ? w.ball.relative_m.y : w.target_goal.relative_m.y;
    m->turn_dir = side >= 0.0 ? +1 : -1;
  }
  if (!m->scanning) {
    m->scan.start(/*clockwise=*/m->turn_dir < 0, skills::default_scan_rect(in.ctx->head));
    m->scanning = true;
  }
  const skills::HeadTarget head = m->scan.step();
  s.walk.head_type = head.head_type;
  s.walk.head_tilt_rad = head.tilt_rad;
  s.walk.head_pan_rad = head.pan_rad;
  const double turn = m->turn_dir * in.ctx->walk.max_turn_rad_per_step;
  s.walk.turn_ccw_rad_per_step = turn;
  m->turned_rad += std::abs(turn) / in.ctx->ticks_per_step();
  if (m->turned_rad >= 2.0 * kPi) s.result = SkillResult::kDone;
  return s;
}

SkillStep gain_confidence(const SkillInputs& in, SkillMemory* m) {
  SkillStep s;
  s.walk = in.ctx->base_command();  // standing: the seed triangulates only while stationary
  const WorldState& w = *in.world;
  const bool confident = w.pose_confidence >= in.params->confident;
  const bool timed_out = m->ticks * kTickS >= kGainTimeoutS;
  if ((confident || timed_out) && w.ball.known) {
    // Back to the remembered ball.
    const skills::HeadTarget head = skills::head_angles_for(w.ball.relative_m, in.ctx->ball_radius_m, in.ctx->head);
    s.walk.head_tilt_rad = head.tilt_rad;
    s.walk.head_pan_rad = head.pan_rad;
    if (++m->back_ticks >= kLookBackTicks) s.result = SkillResult::kDone;
    return s;
  }
  if (confident || timed_out) {
    s.result = SkillResult::kDone;
    return s;
  }
  // Sweep the full pan range level: the six beacons stand around the border.
  pan_sweep(m->ticks, in.ctx->head.pan_max_rad, kBeaconTiltRad, &s.walk);
  return s;
}

}  // namespace legged::robot::challenge::detail
