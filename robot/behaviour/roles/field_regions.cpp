#include "robot/behaviour/roles/field_regions.h"

#include <cmath>

namespace legged::robot::roles {

int field_region(const Vec2& team_m, const FieldModel& field) {
  const double third = field.def().length_m / 3.0;
  const double from_own_line = team_m.x + field.half_length_m();
  const bool edge = std::abs(team_m.y) > field.half_width_m() - kEdgeBandM;
  if (from_own_line < third) return edge ? 2 : 1;
  if (from_own_line < 2.0 * third) return edge ? 3 : 4;
  return edge ? 5 : 6;
}

bool is_edge_region(int region) { return region == 2 || region == 3 || region == 5; }

Vec2 seed_cm_to_team_m(double x_cm, double y_cm, const FieldModel& field) {
  return {y_cm / 100.0 - field.half_length_m(), field.half_width_m() - x_cm / 100.0};
}

}  // namespace legged::robot::roles
