// What every shared skill (seed chapter 7) needs besides the world model:
// the team's walk limits, the head's geometry and limits, the ball's size
// and the team's behaviour parameters. Built once per robot.
//
// PROVIDES: base_command() (the team's walk type and step period, head
// absolute and level, zero motion) and limit() (forward/left scaled into
// the ellipse of the per-step maxima, turn clamped, head clamped to its
// limits), so every skill's WalkCommand is one PWalk can execute as asked.
#pragma once

#include "common/config/robot_model.h"
#include "robot/behaviour/behaviour_def.h"
#include "robot/motion/team_walk_def.h"
#include "robot/core/walk_command.h"

namespace legged::robot::skills {

// The sensor readings skills use besides the world model.
struct SkillSensors {
  double mouth_load = 0.0;  // 0..1 (worldsim/sensors/robot_sensors.h)
  bool chin_switch = false;
  double head_tilt_rad = 0.0;  // joint readings
  double head_pan_rad = 0.0;
};

struct SkillContext {
  TeamWalkDef walk;
  HeadDef head;
  BehaviourDef params;
  double ball_radius_m = 0.0425;
  double body_half_length_m = 0.12;  // body centre to the chest

  WalkCommand base_command() const;
  WalkCommand limit(WalkCommand cmd) const;
  // Ticks one walking step (half a locus cycle, PG x 8 ms) lasts, at least 1.
  int ticks_per_step() const;
};

// Walk type of the low stance (seed 7.2: the fast trot's table is the low one).
constexpr WalkType kLowStanceWalkType = WalkType::kFastTrot;

}  // namespace legged::robot::skills
