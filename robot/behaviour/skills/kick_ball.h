// KickBall (seed 7.2 with the kick of 6.4): approach, trap the ball under
// the head, align with at most a few rotational steps, kick (walk type 2).
//
// REQUIRES: start(), then one step() per tick with the WorldState, the
//           sensors (mouth load) and the aim point (body frame, usually the
//           target goal); the SkillContext (params: approach_speed_fraction,
//           kick_heading_deg, kick_align_steps).
// PROVIDES: step(): the tick's WalkCommand; phase() tells where the skill
//           is. Phases:
//   - kApproach: the ball seen, its bearing within +-kick_heading_deg:
//     forward at approach_speed_fraction of the maximum, slowing linearly
//     to kFinalSpeedFraction over the last kSlowRangeM before the chest
//     (so the ball is trapped, not bounced away), turning at the ball; the head pans with the ball, its tilt held at kClearTiltRad so
//     the head just clears it. A seen ball outside the heading window:
//     kAborted. Losing sight with the ball last seen within
//     kTrapRangeM: kTrap (a ball lost farther away: kAborted).
//   - kTrap: the low stance (walk type kLowStanceWalkType), head straight
//     down over the ball, mouth closed, creeping forward (at least
//     kCreepFraction of the maximum) until the mouth feels the ball
//     (mouth_load >= kMouthFeelLoad): kAlign once felt (from the second
//     trap tick); nothing felt within two steps, or the ball seen again:
//     kAborted.
//   - kAlign: rotational steps toward the aim (each at most kAlignTurnRad,
//     one step = ticks_per_step ticks), at most kick_align_steps of them
//     and only while the aim is off by more than kAlignedRad; the ball must
//     stay felt (else kAborted); then kKick.
//   - kKick: walk type 2 for kKickTicks ticks (the kick's two poses), then
//     kDone.
// Deterministic state machine, no allocation.
#pragma once

#include "common/core/geometry.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::skills {

constexpr double kClearTiltRad = -0.15;   // head just above the ball on the approach
constexpr double kTrapRangeM = 0.45;      // a ball lost this close went under the head
constexpr double kMouthFeelLoad = 0.15;   // mouth load that counts as the ball felt
constexpr double kAlignTurnRad = 0.2;     // per rotational step with the ball trapped
constexpr double kAlignedRad = 0.12;      // aim this close: no more aligning
constexpr int kKickTicks = 12;            // 50 frames of the kick and a little
constexpr double kChestGapM = 0.01;       // ball this far ahead of the chest: trapped
constexpr double kSlowRangeM = 0.25;      // approach slows over the last this much before the chest
constexpr double kFinalSpeedFraction = 0.3;  // of max forward, at the chest
constexpr double kHeadDownToleranceRad = 0.15;  // head reading this near its lowest: "down"
constexpr double kCreepFraction = 0.2;    // of max forward, creeping in the trap until the ball is felt

enum class KickPhase { kIdle, kApproach, kTrap, kAlign, kKick, kDone, kAborted };
const char* kick_phase_name(KickPhase p);

// Whether a kick can start now: the ball seen, within params.kick_range_m,
// its bearing within kick_heading_deg, the aim within kick_aim_deg of it.
bool can_kick(const WorldState& world, const Vec2& aim_m, const SkillContext& ctx);

class KickBall {
 public:
  void start();
  WalkCommand step(const WorldState& world, const SkillSensors& sensors, const Vec2& aim_m, const SkillContext& ctx);
  KickPhase phase() const { return phase_; }
  bool running() const {
    return phase_ == KickPhase::kApproach || phase_ == KickPhase::kTrap || phase_ == KickPhase::kAlign ||
           phase_ == KickPhase::kKick;
  }

 private:
  KickPhase phase_ = KickPhase::kIdle;
  int phase_ticks_ = 0;
  int align_steps_ = 0;
  double last_seen_distance_m_ = 1e9;
};

}  // namespace legged::robot::skills
