// The RoboCup 2000 challenge behaviour (seed 9.2): Program 2's decision tree
// (striker_tree.h) over the challenge skills (challenge_skills.h), for the
// striker, the collaboration's passer or its shooter (ChallengeParams).
//
// REQUIRES: the robot's id, TeamWalkDef (walk limits), BehaviourDef (skill parameters),
//           RobotModel, FieldModel and ChallengeParams; each tick the
//           WorldState and the BehaviourInputs (GameState, sensors). Never truth.
// PROVIDES: Behaviour::decide(): the tick's BehaviourOutput, skill named
//           "challenge.<skill>". The tree is traversed every tick (the
//           seed's 25 times a second) and its leaf fired at once, unless a
//           run of skills is under way: a run continues skill by skill
//           (each one's done starts the next) until its last is done or
//           one fails; then the tree decides again. Outside PLAYING it
//           stands and forgets the run.
// Deterministic: no randomness, no clock.
#pragma once

#include "common/config/robot_model.h"
#include "robot/behaviour/behaviour_def.h"
#include "robot/motion/team_walk_def.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour.h"
#include "robot/behaviour/challenge/challenge_params.h"
#include "robot/behaviour/challenge/challenge_skills.h"
#include "robot/behaviour/challenge/striker_tree.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"

namespace legged::robot::challenge {

class ChallengeBehaviour : public Behaviour {
 public:
  ChallengeBehaviour(RobotId id, const TeamWalkDef& walk, const BehaviourDef& behaviour, const RobotModel& model,
                     const FieldModel& field, const ChallengeParams& params);

  BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in) override;

  // The tree's inputs for a WorldState (for monitors and tests).
  TreeInputs tree_inputs(const WorldState& world) const;
  // The aim (body frame): the target goal (its mouth centre, or
  // params.aim_behind_mouth_share of its depth behind it), or the nearer
  // beacon beside it.
  Vec2 aim_of(const WorldState& world) const;
  // reachable_line_up_point (line_up.h) for this tick, body frame.
  Vec2 line_up_of(const WorldState& world) const;
  // The defensive position (team frame): params.defence_team_m, or for a
  // receiver (params.receive_pass) believing the ball in the back half the
  // receiving point on the expected pass line (pass_receiving.h).
  Vec2 defence_team_of(const WorldState& world) const;
  // The walk with the half guard applied (params.half_guard_m; kAny: as is).
  WalkCommand guard_half(WalkCommand walk, const WorldState& world) const;

 private:
  void start(const SkillRun& run);

  RobotId id_;
  FieldModel field_;
  skills::SkillContext ctx_;
  ChallengeParams params_;
  SkillRun run_;
  int run_index_ = -1;  // -1: no run under way
  SkillMemory memory_;
};

}  // namespace legged::robot::challenge
