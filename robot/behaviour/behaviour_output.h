// One tick's decision of a behaviour (robot/behaviour/behaviour.h).
#pragma once

#include <string>

#include "robot/core/walk_command.h"
#include "teamcomm/team_report.h"

namespace legged::robot {

struct BehaviourOutput {
  WalkCommand walk;
  std::string skill;  // e.g. "kick.approach", "goalie.defend", for monitors
  teamcomm::Role role = teamcomm::Role::kForward;
  teamcomm::Intention intention = teamcomm::Intention::kNone;
};

}  // namespace legged::robot
