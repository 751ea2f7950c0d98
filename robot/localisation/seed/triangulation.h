// Triangulation from two landmarks (seed report 5.1, after the 1999 team):
// the robot stands where the circles of the measured distances around the
// two landmarks cross; of the two crossings, the one whose bearings to the
// landmarks differ as measured is chosen, and the heading follows from the
// bearings.
//
// REQUIRES: two distinct landmark positions (team frame), the measured
//           ground distances (m) and body-frame bearings (rad) to them.
// PROVIDES: the robot pose, or nothing when the landmarks coincide or a
//           distance is not positive. Circles that do not meet (noisy
//           distances) are resolved at their closest approach.
#pragma once

#include <optional>

#include "common/core/geometry.h"

namespace legged::robot::localisation {

struct LandmarkFix {
  Vec2 position_m;
  double distance_m = 0.0;
  double bearing_rad = 0.0;
};

std::optional<Pose2D> triangulate(const LandmarkFix& a, const LandmarkFix& b);

}  // namespace legged::robot::localisation
