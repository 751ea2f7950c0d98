// Builds the localisers' inputs from the robot's Percepts
// (robot/perception/percepts.h, header-only types).
//
// REQUIRES: one image's Percepts and which goal the team attacks.
// PROVIDES: LandmarkObservations, the ball sighting and the obstacle
//           sightings (each recognised robot: red-marked -> ObstacleId::kRed,
//           blue-marked -> kBlue, seed 9.2.4), measured from the body centre
//           (the percepts' ground-projected position_m, not the
//           neck-relative distance_m/bearing_rad). Percepts carry no goal
//           bounding box, so box_width_px/box_height_px stay 0 (unknown) and
//           the obstruction guess is skipped; confidences pass through.
#pragma once

#include <optional>
#include <vector>

#include "robot/localisation/ball_model.h"
#include "robot/localisation/localiser.h"
#include "robot/localisation/obstacle_model.h"
#include "robot/perception/percepts.h"

namespace legged::robot::localisation {

LandmarkObservations landmarks_from_percepts(const Percepts& percepts, bool attacks_yellow);
std::optional<BallObservation> ball_from_percepts(const Percepts& percepts);
std::vector<ObstacleSighting> obstacles_from_percepts(const Percepts& percepts);

}  // namespace legged::robot::localisation
