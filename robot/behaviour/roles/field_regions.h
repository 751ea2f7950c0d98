// The Forward's field regions (seed figure 11, as DESIGN section 8 reads
// it) and the seed's own field coordinates, both in the team frame (+x
// toward the target goal, origin at the centre spot, metres).
//
// Regions: the field split lengthwise into defensive, middle and attacking
// thirds and widthwise into a kEdgeBandM band along each side wall and the
// centre. 1 defensive centre, 2 defensive edges, 3 middle edges, 4 middle
// centre, 5 attacking edges, 6 attacking centre. Points beyond the field
// fall into the region of the nearest field point. Pure.
//
// Seed coordinates (8.1.2's defensive position (50, 100)): centimetres
// from the own-goal corner on the robot's left when it faces the target
// goal; x across the field to the right, y along it toward the target.
#pragma once

#include "common/core/geometry.h"
#include "common/field/field_model.h"

namespace legged::robot::roles {

constexpr double kEdgeBandM = 0.3;

int field_region(const Vec2& team_m, const FieldModel& field);
// Regions 2, 3 and 5: along a side wall.
bool is_edge_region(int region);

Vec2 seed_cm_to_team_m(double x_cm, double y_cm, const FieldModel& field);

}  // namespace legged::robot::roles
