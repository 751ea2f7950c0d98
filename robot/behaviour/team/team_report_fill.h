// The TeamReport a robot would tell its teammates this tick, from its own
// beliefs (RobotOutputs::team_report; teamcomm/ decides when it is sent).
//
// REQUIRES: the robot's id, the tick, its WorldState and Belief (field
//           frame) and the behaviour's role and intention.
// PROVIDES: a TeamReport: pose and confidence, ball (field frame), its
//           confidence and age (0 when never seen: ball_known false), role,
//           intention. Pure.
#pragma once

#include "common/core/robot_id.h"
#include "robot/core/robot_brain.h"
#include "robot/localisation/world_model.h"
#include "teamcomm/team_report.h"

namespace legged::robot::team {

teamcomm::TeamReport make_team_report(RobotId id, int64_t tick, const WorldState& world, const Belief& belief,
                                      teamcomm::Role role, teamcomm::Intention intention);

}  // namespace legged::robot::team
