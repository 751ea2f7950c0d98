// What makes one challenge robot differ from another (seed 9.2.1-9.2.3):
// the striker, and the collaboration's passer and shooter, run the same
// tree and skills with these parameters. Distances in metres, team frame
// (+x toward the target goal, 0 = the halfway line).
//
// PROVIDES: striker_params / passer_params / shooter_params for a field,
// each a valid set; a default-constructed one is the striker's on the
// default field.
#pragma once

#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/behaviour/challenge/striker_tree.h"

namespace legged::robot::challenge {

// Where the ball is walked and shot to.
enum class AimKind {
  kTargetGoal,  // the striker and the shooter
  kGoalBeacon,  // the passer: the nearer beacon beside the target goal (seed 9.2.3)
};

struct ChallengeParams {
  HalfConfinement half = HalfConfinement::kAny;
  Vec2 defence_team_m{0.75, 0.0};  // "the middle of the front half" (striker)
  AimKind aim = AimKind::kTargetGoal;
  // kTargetGoal: aim this share of the goal's depth behind the mouth centre
  // (the shooter: 1, the back of the goal; docs/challenges.md has the
  // measurements that keep the striker at the mouth).
  double aim_behind_mouth_share = 0.0;
  double close_m = 0.30;  // Program 2 line 9
  // Localisation (GAINCONFIDENCE): below low the tree looks for beacons;
  // the skill ends once confidence reaches confident (or on its timeout).
  double low_confidence = 150.0;
  double confident = 500.0;
  // ALIGN: lined up when the robot-ball line is within aligned_deg of the
  // ball-aim line and the ball within aligned_deg of straight ahead.
  double aligned_deg = 20.0;
  // CHINWALK ends ready to SHOOT: the aim this close and within
  // shoot_aim_deg of the heading, or (passer) the robot past shoot_from_x_m.
  double shoot_range_m = 0.9;
  double shoot_aim_deg = 12.0;
  double shoot_from_x_m = 1e9;  // team-frame x; the passer's is just short of halfway
  double confinement_margin_m = 0.05;
  // The collaboration's half guard: once the believed body centre is within
  // half_guard_m of the robot's line, no walk step takes it further toward
  // the line (the step's component across it is dropped), whatever the
  // skill asks for; turning and stepping along the line are kept.
  double half_guard_m = 0.15;
  // The collaboration's shooter (pass_receiving.h): while it believes the
  // ball in the back half it waits on the expected pass line at x
  // receive_x_m instead of at defence_team_m.
  bool receive_pass = false;
  double receive_x_m = 0.75;
  // The obstacles challenge (seed 9.2.4): walks round the obstacle map's
  // robots with the path planner, and the IR step-away.
  bool avoid_obstacles = false;
};

ChallengeParams striker_params(const FieldModel& field);
ChallengeParams passer_params(const FieldModel& field);
ChallengeParams shooter_params(const FieldModel& field);
ChallengeParams obstacle_striker_params(const FieldModel& field);

}  // namespace legged::robot::challenge
