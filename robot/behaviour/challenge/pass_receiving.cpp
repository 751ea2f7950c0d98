#include "robot/behaviour/challenge/pass_receiving.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::challenge {

Vec2 pass_line_beacon_team_m(const Vec2& ball_team_m, const FieldModel& field) {
  // The beacons level with the target goal line stand at the same |x|, |y|
  // in either team frame; the field model's yellow pair gives the numbers.
  const Vec2 beacon = field.beacons()[0].position_m;
  const double side = ball_team_m.y >= 0.0 ? 1.0 : -1.0;
  return {std::abs(beacon.x), side * std::abs(beacon.y)};
}

Vec2 receiving_point_team_m(const Vec2& ball_team_m, const FieldModel& field, double receive_x_m) {
  const Vec2 beacon = pass_line_beacon_team_m(ball_team_m, field);
  const double limit_y = field.half_width_m() - kReceiveWallClearM;
  double y = beacon.y;
  const double run_x = beacon.x - ball_team_m.x;
  if (run_x > 1e-6 && receive_x_m < beacon.x) {
    const double t = std::clamp((receive_x_m - ball_team_m.x) / run_x, 0.0, 1.0);
    y = ball_team_m.y + t * (beacon.y - ball_team_m.y);
  }
  return {receive_x_m, std::clamp(y, -limit_y, limit_y)};
}

}  // namespace legged::robot::challenge
