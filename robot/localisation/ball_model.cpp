#include "robot/localisation/ball_model.h"

#include <algorithm>

#include "robot/localisation/seed/seed_update.h"

namespace legged::robot::localisation {

void BallModel::forget() {
  known_ = false;
  position_m_ = {};
  confidence_ = 0.0;
}

void BallModel::update(const std::optional<BallObservation>& sighting, const RobotPoseEstimate& robot) {
  confidence_ *= params_.confidence_decay_per_frame;
  if (!sighting || sighting->confidence <= 0.0) return;
  const Vec2 seen = robot.pose().to_parent(Vec2::from_polar(sighting->distance_m, sighting->bearing_rad));
  const double cf = std::min(sighting->confidence, 1000.0);
  const bool moved = known_ && params_.replace_beyond_m > 0.0 && (seen - position_m_).norm() > params_.replace_beyond_m;
  const double r = known_ && !moved ? beacon_rate(cf, confidence_) : 1.0;
  position_m_ = blend_position(position_m_, seen, r);
  confidence_ = std::clamp(confidence_ * (1.0 - r) + cf * r, 0.0, 1000.0);
  known_ = true;
}

}  // namespace legged::robot::localisation
