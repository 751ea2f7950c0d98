#include "common/field/kickoff.h"

#include <algorithm>

namespace legged {

namespace {

// Distances in metres. The goalie stands this far in front of its goal line.
constexpr double kGoalieFromLineM = 0.2;
// The kicking-off striker's body centre stands this far behind the ball at
// the centre spot: half the 0.24 m body plus the ball's radius plus a few
// millimetres, so the robot touches nothing when it is placed.
constexpr double kStrikerBehindBallM = 0.17;
// Lateral offset of the two field players (players 2 and 3).
constexpr double kFieldPlayerYM = 0.4;

}  // namespace

Pose2D kickoff_pose(const FieldModel& field, RobotId id, bool attacks_yellow, bool kicking_off) {
  // A team's own half is the half of the goal it defends: the blue goal
  // (-x) for a team attacking yellow.
  const double own_side = attacks_yellow ? -1.0 : 1.0;
  const double heading_rad = attacks_yellow ? 0.0 : kPi;
  const double hx = field.half_length_m();
  // Keep the field players clear of the side walls on narrow fields.
  const double field_y = std::min(kFieldPlayerYM, 0.6 * field.half_width_m());

  switch (id.player) {
    case 1:
      return {own_side * (hx - kGoalieFromLineM), 0.0, heading_rad};
    case 2:
      if (kicking_off) return {own_side * kStrikerBehindBallM, 0.0, heading_rad};
      return {own_side * hx / 3.0, field_y, heading_rad};
    default:
      return {own_side * hx / 3.0, -field_y, heading_rad};
  }
}

}  // namespace legged
