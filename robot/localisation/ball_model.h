// The seed's ball model (report section 5.3): the ball is kept as a team-
// frame position (x, y) with a confidence, so that it stays put in the
// world model while the robot walks without seeing it; distance and
// heading are derived from the robot's pose for output.
//
// REQUIRES (per camera frame): update(sighting or nothing, robot pose
//           estimate). A sighting is body-frame distance/bearing with BallCF.
// PROVIDES: position_m(), confidence(), and relative distance_m/bearing_rad
//           from a pose.
// Rules: each frame the confidence decays by BallModelParams::
//   confidence_decay_per_frame. A sighting is mapped to the team frame
//   through the pose estimate and blended with the stored position exactly
//   as the robot position is (seed_update.h: r = beacon_rate(BallCF,
//   current ball CF)); the confidence becomes CurrentCF (1 - r) + BallCF r.
//   The first sighting (stored confidence 0) therefore replaces the stored
//   position. forget() drops the ball (the referee re-placed it).
// Beyond the seed (BallModelParams::replace_beyond_m; seed_only() turns it
//   off): a sighting farther than that from the stored ball replaces it
//   (r = 1). The ball was kicked or re-placed; blending at the seed's rate
//   (0.4 x ...) left the model trailing a moving ball by 0.3-1 m
//   (loc-eval chase).
#pragma once

#include <optional>

#include "common/core/geometry.h"
#include "robot/localisation/localiser.h"

namespace legged::robot::localisation {

struct BallObservation {
  double distance_m = 0.0;   // ground distance from the body centre
  double bearing_rad = 0.0;  // body frame
  double confidence = 0.0;   // BallCF, 0..1000
};

struct BallModelParams {
  // The seed decays every confidence per frame; the ball moves, so it
  // fades faster than the pose: half-life ~0.55 s at 25 Hz.
  double confidence_decay_per_frame = 0.95;
  double replace_beyond_m = 0.3;  // beyond the seed; <= 0: never (the seed's rule)

  static BallModelParams seed_only() {
    BallModelParams p;
    p.replace_beyond_m = 0.0;
    return p;
  }
};

class BallModel {
 public:
  explicit BallModel(BallModelParams params = BallModelParams()) : params_(params) {}

  void update(const std::optional<BallObservation>& sighting, const RobotPoseEstimate& robot);
  void forget();

  bool known() const { return known_; }
  const Vec2& position_m() const { return position_m_; }  // team frame
  double confidence() const { return confidence_; }
  double distance_m(const Pose2D& robot) const { return robot.to_relative(position_m_).norm(); }
  double bearing_rad(const Pose2D& robot) const { return robot.to_relative(position_m_).angle_rad(); }

 private:
  BallModelParams params_;
  bool known_ = false;
  Vec2 position_m_;
  double confidence_ = 0.0;
};

}  // namespace legged::robot::localisation
