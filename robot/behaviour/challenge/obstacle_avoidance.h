// The obstacles challenge's additions to the striker (seed 9.2.4): the
// walking skills go round the obstacle map's robots by the path planner,
// and the IR step-away overrides everything when a robot is too close.
//
// REQUIRES: the skill that ran and its SkillInputs, the WorldState (its
//           obstacles: the world model's map fed by robot recognition), the
//           tick's BehaviourInputs (IR range, head pan), the field and the
//           SkillContext; the BehaviourOutput the skill made.
// PROVIDES: avoid_obstacles() rewrites out in place:
//   - IR step-away (planning/ir_step_away.h) active: its sideways step,
//     head unchanged; skill "challenge.irstepaway".
//   - else for GOBEHIND (destination: the point behind the ball on the
//     line-up) and a walking POSDEFENSE (the defensive position), with at
//     least one known obstacle and the straight path blocked by a circle
//     of obstacle_clearance_m(): the legs follow plan_path's waypoint
//     (planning/path_step.h), facing the ball when it is known, the head
//     as the skill set it; the skill name gets ".planned".
//   - otherwise out is left as it is.
// Pure.
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/behaviour/challenge/challenge_skills.h"
#include "robot/core/sensor_inputs.h"

namespace legged::robot::challenge {

// The planner's circle about each obstacle (the seed's X cm) for one plan:
// as big as kMaxObstacleClearanceM while the destination stays
// kDestinationRoomM outside it, shrinking toward a destination near an
// obstacle (the ball beside the blue robot) down to kMinObstacleClearanceM
// (the planner's own default: half a body length of each robot plus 6 cm).
// A fixed 0.30 m scored 74 % without contact over 300 trials, 0.50 m 68 %
// (it cost more goals than the contacts it saved); this rule 80 %
// (docs/challenges.md, "Choices measured"). No obstacles: the biggest.
constexpr double kMinObstacleClearanceM = 0.30;
constexpr double kMaxObstacleClearanceM = 0.50;
constexpr double kDestinationRoomM = 0.10;
double obstacle_clearance_m(const Vec2& destination_m, const std::vector<Vec2>& obstacles_m);

void avoid_obstacles(ChallengeSkill ran, const WorldState& world, const BehaviourInputs& in, const SkillInputs& si,
                     const FieldModel& field, const skills::SkillContext& ctx, BehaviourOutput* out);

}  // namespace legged::robot::challenge
