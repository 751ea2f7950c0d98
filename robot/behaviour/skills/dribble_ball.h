// DribbleBall (seed 7.3): bump the ball forward between the front legs.
//
// REQUIRES: start(), then one step() per tick with the WorldState, the
//           sensors (mouth load, chin switch) and the SkillContext (params:
//           approach_speed_fraction, dribble_heading_deg,
//           dribble_blind_ticks, dribble_knock_ticks).
// PROVIDES: step(): the tick's WalkCommand; phase():
//   - kApproach: as KickBall's approach (ball seen within
//     +-dribble_heading_deg, approach speed, turning at the ball), the
//     mouth held kDribbleMouthRad open so the ball just bumps it; the head
//     tracks the ball (TrackBall). A seen ball outside the window: kAborted.
//     Sight lost: kBlind.
//   - kBlind: walk on forward blind at the approach speed; a counter of
//     dribble_blind_ticks runs down, and each new knock on the mouth (load
//     rising past kMouthFeelLoad, or the chin switch closing) adds
//     dribble_knock_ticks, up to twice the start value. At zero: the ball
//     seen: kDone (the strategy may start again, seamlessly); unseen:
//     kBackUp.
//   - kBackUp: kBackUpSteps steps backward (head low, looking), ending at
//     once when the ball is seen: kDone.
#pragma once

#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::skills {

constexpr double kDribbleMouthRad = -0.35;  // partly open (PWalk mouth: 0 closed)
constexpr int kBackUpSteps = 2;

enum class DribblePhase { kIdle, kApproach, kBlind, kBackUp, kDone, kAborted };
const char* dribble_phase_name(DribblePhase p);

class DribbleBall {
 public:
  void start();
  WalkCommand step(const WorldState& world, const SkillSensors& sensors, const SkillContext& ctx);
  DribblePhase phase() const { return phase_; }
  bool running() const {
    return phase_ == DribblePhase::kApproach || phase_ == DribblePhase::kBlind || phase_ == DribblePhase::kBackUp;
  }

 private:
  DribblePhase phase_ = DribblePhase::kIdle;
  int counter_ = 0;
  bool was_knocked_ = false;
};

}  // namespace legged::robot::skills
