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
//
// Beyond the seed (named so, used by SeedLocaliser when its params ask):
//   - conditioning: a distance error e moves the crossing by about
//     e / sin(s), s the angle at the robot between the two landmark
//     directions, i.e. the measured bearing difference. Two beacons in one
//     57.6 degree image are seldom more than ~40 degrees apart, so the fix
//     easily moves by 2-3 times the distance error. well_conditioned()
//     refuses a pair whose |sin(s)| is below sin(min_separation_rad).
//   - consistency: the fix must agree with all four measurements, the two
//     distances (circles that miss each other leave a distance residual)
//     and the two bearings (the heading is their circular mean, so a
//     bearing residual says the bearings disagree with the distances).
//     triangulation_residuals() gives the worst of each.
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

// |sin(bearing difference)| >= sin(min_separation_rad), min_separation_rad
// in [0, pi/2]; 0 accepts every pair (the seed's rule).
bool well_conditioned(const LandmarkFix& a, const LandmarkFix& b, double min_separation_rad);

struct TriangulationResiduals {
  double distance_m = 0.0;   // max over a, b of | |landmark - fix| - measured distance |
  double bearing_rad = 0.0;  // max over a, b of |bearing the fix predicts - measured bearing|
};
TriangulationResiduals triangulation_residuals(const LandmarkFix& a, const LandmarkFix& b, const Pose2D& fix);

}  // namespace legged::robot::localisation
