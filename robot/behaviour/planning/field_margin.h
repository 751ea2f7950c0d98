// How far a point is inside the field's border, for the path planner's
// edge rule (seed 9.2.4: no path within 20 cm of the field edge).
//
// REQUIRES: a FieldModel (field frame, metres) and a point.
// PROVIDES: distance_inside_field_m(): the distance to the nearest border
//   line (side walls, goal lines, the four bevelled corner cuts), positive
//   inside the field, negative outside. The goal mouths count as border:
//   no path is planned through a goal.
// The field is convex, so the set of points at least m inside it is convex
// too: a straight segment between two such points stays m inside all along.
#pragma once

#include "common/core/geometry.h"
#include "common/field/field_model.h"

namespace legged::robot::behaviour::planning {

double distance_inside_field_m(const FieldModel& field, const Vec2& p_m);

}  // namespace legged::robot::behaviour::planning
