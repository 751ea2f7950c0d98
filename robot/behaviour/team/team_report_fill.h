// The TeamReport a robot would tell its teammates this tick, from its own
// beliefs (RobotOutputs::team_report; teamcomm/ decides when it is sent).
//
// REQUIRES: the robot's id, the tick, its WorldState and Belief (field
//           frame), the behaviour's role and intention, the field.
// PROVIDES: a TeamReport: pose and confidence, ball (field frame), its
//           confidence and age (0 when never seen: ball_known false), role,
//           intention. The ball is told sanely: a belief at most
//           kBallOutsideToleranceM beyond the field is moved to the nearest
//           field point (goal mouths included, clamp_ball_to_field); one
//           farther out came through a wrong pose (typically a Goalie
//           turning on the spot) and is told as unknown (ball_known false).
//           So the teammates' mailboxes, which refuse a report whose ball is
//           more than 1 m outside, do not throw away its pose with it. Pure.
#pragma once

#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/core/belief.h"
#include "robot/localisation/world_model.h"
#include "teamcomm/team_report.h"

namespace legged::robot::team {

constexpr double kBallOutsideToleranceM = 0.10;

// The field point nearest to ball_m: |y| within the walls, |x| within the
// goal lines, or the goal's depth when |y| is within the goal mouth.
Vec2 clamp_ball_to_field(const Vec2& ball_m, const FieldModel& field);

teamcomm::TeamReport make_team_report(RobotId id, int64_t tick, const WorldState& world, const Belief& belief,
                                      teamcomm::Role role, teamcomm::Intention intention, const FieldModel& field);

}  // namespace legged::robot::team
