#include "robot/localisation/localiser.h"

namespace legged::robot::localisation {

Pose2D convert_field_team(const Pose2D& pose, bool attacks_yellow) {
  if (attacks_yellow) return pose;
  return {-pose.x_m, -pose.y_m, normalize_angle_rad(pose.heading_rad + kPi)};
}

Vec2 convert_field_team(const Vec2& point, bool attacks_yellow) {
  return attacks_yellow ? point : Vec2{-point.x, -point.y};
}

TeamLandmarks make_team_landmarks(const FieldModel& field, bool attacks_yellow) {
  TeamLandmarks t;
  for (size_t i = 0; i < t.beacons_m.size(); ++i) {
    t.beacons_m[i] = convert_field_team(field.beacons()[i].position_m, attacks_yellow);
  }
  const GoalColour target = attacks_yellow ? GoalColour::kYellow : GoalColour::kBlue;
  const GoalColour own = attacks_yellow ? GoalColour::kBlue : GoalColour::kYellow;
  t.target_goal_m = convert_field_team(field.goal_centre_m(target), attacks_yellow);
  t.own_goal_m = convert_field_team(field.goal_centre_m(own), attacks_yellow);
  t.half_length_m = field.half_length_m();
  t.half_width_m = field.half_width_m();
  return t;
}

}  // namespace legged::robot::localisation
