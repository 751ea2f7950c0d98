// The seed's obstacle model for the obstacle-avoidance challenge (report
// section 9.2.4): up to two stationary obstacles (one red-marked, one
// blue-marked robot), each kept as a team-frame position averaged over all
// its sightings.
//
// REQUIRES: per sighting, which obstacle, its body-frame distance (m) and
//           bearing (rad) from the robot body, and the robot pose estimate.
// PROVIDES: per obstacle, whether it is known, its position and the number
//           of sightings folded in.
// Rule: the sighting is mapped to the field through the pose and blended
//   with learning rate alpha = 1 / sqrt(n), n the number of sightings
//   including this one:  obstacle = (1 - alpha) obstacle + alpha sighting.
//   The first sighting (alpha = 1) sets the position.
#pragma once

#include <array>

#include "common/core/geometry.h"
#include "robot/localisation/localiser.h"

namespace legged::robot::localisation {

enum class ObstacleId { kRed = 0, kBlue = 1 };

// One sighting, body frame, from the body centre.
struct ObstacleSighting {
  ObstacleId id = ObstacleId::kRed;
  double distance_m = 0.0;
  double bearing_rad = 0.0;
};

struct ObstacleEstimate {
  bool known = false;
  Vec2 position_m;  // team frame
  int observations = 0;
};

class ObstacleModel {
 public:
  // The learning rate for the n-th sighting (n >= 1).
  static double learning_rate(int n);

  void observe(ObstacleId id, double distance_m, double bearing_rad, const Pose2D& robot_team);
  void observe(const ObstacleSighting& s, const Pose2D& robot_team) {
    observe(s.id, s.distance_m, s.bearing_rad, robot_team);
  }
  const ObstacleEstimate& obstacle(ObstacleId id) const { return obstacles_[static_cast<int>(id)]; }
  void clear() { obstacles_ = {}; }

 private:
  std::array<ObstacleEstimate, 2> obstacles_{};
};

}  // namespace legged::robot::localisation
