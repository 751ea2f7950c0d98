// The obstacles challenge's additions to the striker (seed 9.2.4): the
// walking skills go round the obstacle map's robots by the path planner,
// and the IR step-away overrides everything when a robot is too close.
//
// REQUIRES: the skill that ran and its SkillInputs, the WorldState (its
//           obstacles: the world model's map fed by robot recognition), the
//           tick's RobotInputs (IR range, head pan), the field and the
//           SkillContext; the BehaviourOutput the skill made.
// PROVIDES: avoid_obstacles() rewrites out in place:
//   - IR step-away (planning/ir_step_away.h) active: its sideways step,
//     head unchanged; skill "challenge.irstepaway".
//   - else for GOBEHIND (destination: the point behind the ball on the
//     line-up) and a walking POSDEFENSE (the defensive position), with at
//     least one known obstacle and the straight path blocked: the legs
//     follow plan_path's waypoint (planning/path_step.h), facing the ball
//     when it is known, the head as the skill set it; the skill name gets
//     ".planned".
//   - otherwise out is left as it is.
// Pure.
#pragma once

#include "common/field/field_model.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/behaviour/challenge/challenge_skills.h"

namespace legged::robot::challenge {

constexpr double kObstacleClearanceM = 0.50;  // the planner's circle radius about each obstacle

void avoid_obstacles(ChallengeSkill ran, const WorldState& world, const RobotInputs& in, const SkillInputs& si,
                     const FieldModel& field, const skills::SkillContext& ctx, BehaviourOutput* out);

}  // namespace legged::robot::challenge
