#include "robot/behaviour/planning/field_margin.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::behaviour::planning {

double distance_inside_field_m(const FieldModel& field, const Vec2& p) {
  const double to_end_m = field.half_length_m() - std::abs(p.x);
  const double to_side_m = field.half_width_m() - std::abs(p.y);
  // The corner cut is the line (to_end + to_side) = bevel at 45 degrees.
  const double to_corner_m = (to_end_m + to_side_m - field.def().corner_bevel_m) / std::sqrt(2.0);
  return std::min({to_end_m, to_side_m, to_corner_m});
}

}  // namespace legged::robot::behaviour::planning
