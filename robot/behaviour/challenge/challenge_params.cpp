#include "robot/behaviour/challenge/challenge_params.h"

namespace legged::robot::challenge {

ChallengeParams striker_params(const FieldModel& field) {
  ChallengeParams p;
  p.defence_team_m = {field.half_length_m() / 2.0, 0.0};
  return p;
}

ChallengeParams passer_params(const FieldModel& field) {
  ChallengeParams p;
  p.half = HalfConfinement::kBack;
  p.defence_team_m = {-field.half_length_m() / 2.0, 0.0};
  p.aim = AimKind::kGoalBeacon;
  p.shoot_from_x_m = -0.55;  // "just before it reaches the halfway line"
  p.shoot_range_m = 0.0;     // never by range: the beacon is beyond the goal line
  p.shoot_aim_deg = 20.0;
  return p;
}

ChallengeParams shooter_params(const FieldModel& field) {
  ChallengeParams p = striker_params(field);
  p.half = HalfConfinement::kFront;
  p.receive_pass = true;
  p.aim_behind_mouth_share = 1.0;  // the ball arrives by the corner: no shots along the goal line
  return p;
}

ChallengeParams obstacle_striker_params(const FieldModel& field) {
  ChallengeParams p = striker_params(field);
  p.avoid_obstacles = true;
  return p;
}

}  // namespace legged::robot::challenge
