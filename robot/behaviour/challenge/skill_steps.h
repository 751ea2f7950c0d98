// One function per challenge skill, behind step_skill() (challenge_skills.h
// holds their contract). Internal to robot/behaviour/challenge.
#pragma once

#include "robot/behaviour/challenge/challenge_skills.h"
#include "robot/core/walk_command.h"

namespace legged::robot::challenge::detail {

SkillStep pos_defense(const SkillInputs& in, SkillMemory* m);
SkillStep find_backing_up(const SkillInputs& in, SkillMemory* m);
SkillStep find_turning(const SkillInputs& in, SkillMemory* m);
SkillStep gain_confidence(const SkillInputs& in, SkillMemory* m);
SkillStep reach_out(const SkillInputs& in, SkillMemory* m);
SkillStep touch_chest(const SkillInputs& in, SkillMemory* m);
SkillStep chin_walk(const SkillInputs& in, SkillMemory* m);
SkillStep shoot(const SkillInputs& in, SkillMemory* m);
SkillStep align(const SkillInputs& in, SkillMemory* m);
SkillStep go_side(const SkillInputs& in, SkillMemory* m);
SkillStep go_behind(const SkillInputs& in, SkillMemory* m);

// Head panning +-kPanSweepRad (a triangle wave over ticks), at tilt_rad.
void pan_sweep(int ticks, double amplitude_rad, double tilt_rad, WalkCommand* cmd);

}  // namespace legged::robot::challenge::detail
