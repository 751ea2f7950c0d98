#include "robot/behaviour/challenge/line_up.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::challenge {

LineUpRoom line_up_room(const FieldModel& field, HalfConfinement half, double confinement_margin_m) {
  LineUpRoom r;
  r.min_x_m = -field.half_length_m() + kBodyClearM;
  r.max_x_m = field.half_length_m() - kBodyClearM;
  r.max_abs_y_m = field.half_width_m() - kBodyClearM;
  if (half == HalfConfinement::kFront) r.min_x_m = std::max(r.min_x_m, -confinement_margin_m);
  if (half == HalfConfinement::kBack) r.max_x_m = std::min(r.max_x_m, confinement_margin_m);
  return r;
}

Vec2 line_up_point(const Vec2& ball_team_m, const Vec2& aim_team_m, const FieldModel& field) {
  const double hl = field.half_length_m(), hw = field.half_width_m();
  const Vec2& b = ball_team_m;
  const bool near_end = b.x > hl - kWallBandM;
  const bool near_side = std::abs(b.y) > hw - kWallBandM;
  if (near_side) return {b.x + 1.0, b.y};  // also in a corner: there is no room beside the ball on the wall's side
  if (near_end && std::abs(b.y) > field.def().goal_width_m / 2.0) return {b.x, 0.0};
  return aim_team_m;
}

Vec2 reachable_line_up_point(const Vec2& ball_team_m, const Vec2& preferred_team_m, const LineUpRoom& room) {
  const Vec2 to_preferred = preferred_team_m - ball_team_m;
  if (to_preferred.norm() < 1e-9) return preferred_team_m;
  const double preferred_rad = to_preferred.angle_rad();
  auto stands_in_room = [&](double dir_rad) {
    return room.contains(ball_team_m - Vec2::from_polar(kLineUpStandM, dir_rad));
  };
  if (stands_in_room(preferred_rad)) return preferred_team_m;
  const int steps = static_cast<int>(std::ceil(kPi / kLineUpScanRad));
  for (int k = 1; k <= steps; ++k) {
    for (const double sign : {1.0, -1.0}) {
      const double dir_rad = preferred_rad + sign * k * kLineUpScanRad;
      if (stands_in_room(dir_rad)) return ball_team_m + Vec2::from_polar(1.0, dir_rad);
    }
  }
  return preferred_team_m;
}

}  // namespace legged::robot::challenge
