#include "robot/localisation/obstacle_model.h"

#include <cmath>

namespace legged::robot::localisation {

double ObstacleModel::learning_rate(int n) { return n <= 1 ? 1.0 : 1.0 / std::sqrt(static_cast<double>(n)); }

void ObstacleModel::observe(ObstacleId id, double distance_m, double bearing_rad, const Pose2D& robot_team) {
  ObstacleEstimate& o = obstacles_[static_cast<int>(id)];
  const Vec2 seen = robot_team.to_parent(Vec2::from_polar(distance_m, bearing_rad));
  o.observations += 1;
  const double alpha = learning_rate(o.observations);
  o.position_m = o.position_m * (1.0 - alpha) + seen * alpha;
  o.known = true;
}

}  // namespace legged::robot::localisation
