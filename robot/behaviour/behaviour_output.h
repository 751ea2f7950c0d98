// One tick's decision of a behaviour (robot/behaviour/behaviour.h).
#pragma once

#include <string>

#include "robot/behaviour/skill.h"
#include "robot/core/walk_command.h"
#include "teamcomm/team_report.h"

namespace legged::robot {

struct BehaviourOutput {
  WalkCommand walk;
  Skill skill = Skill::kStand;
  // Qualifiers of the skill, for monitors only (code compares `skill`):
  // the step within it (a kick's or dribble's phase, "approach"; the
  // challenge skill run, "gobehind"), the path planner's walk (".planned")
  // and the penalty fence (roles/penalty_fence.h).
  std::string skill_step;
  bool planned = false;
  bool fenced = false;
  teamcomm::Role role = teamcomm::Role::kForward;
  teamcomm::Intention intention = teamcomm::Intention::kNone;

  // The skill as monitors name it: skill_name(), then "." + skill_step,
  // ".planned", "+fenced" (e.g. "forward.kick.approach+fenced",
  // "challenge.gobehind.planned").
  std::string skill_label() const {
    std::string s = skill_name(skill);
    if (!skill_step.empty()) s += "." + skill_step;
    if (planned) s += ".planned";
    if (fenced) s += "+fenced";
    return s;
  }
};

}  // namespace legged::robot
