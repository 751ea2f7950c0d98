#include "sim_scenario.h"

#include <cmath>

namespace legged::robot::localisation::testing {

BeaconObservation exact_beacon(const TeamLandmarks& landmarks, const Pose2D& robot, int index, double confidence) {
  const Vec2 rel = robot.to_relative(landmarks.beacons_m[index]);
  return {index, rel.norm(), rel.angle_rad(), confidence};
}

Motion scripted_motion(int /*frame*/) { return {0.01, 0.0, 0.01 / 0.6}; }

Scenario::Scenario(SimParams params)
    : params_(params),
      landmarks_(make_team_landmarks(field_, params.attacks_yellow)),
      rng_(params.seed, RngEntity::kRobotBase, 7) {}

SimFrame Scenario::step(const Motion& motion) {
  SimFrame f;
  truth_ = truth_.moved_by(motion.dx_m, motion.dy_m, motion.dheading_rad);
  const double trans_sigma = params_.odometry_noise_frac * std::hypot(motion.dx_m, motion.dy_m);
  const double rot_sigma = params_.odometry_noise_frac * std::abs(motion.dheading_rad);
  f.reported = {motion.dx_m + rng_.normal(0.0, trans_sigma), motion.dy_m + rng_.normal(0.0, trans_sigma),
                motion.dheading_rad + rng_.normal(0.0, rot_sigma)};
  const double pan = params_.pan_amplitude_rad * std::sin(2.0 * kPi * frame_ / params_.pan_period_frames);
  ++frame_;
  for (int i = 0; i < 6; ++i) {
    const BeaconObservation exact = exact_beacon(landmarks_, truth_, i, params_.beacon_cf);
    if (std::abs(normalize_angle_rad(exact.bearing_rad - pan)) > params_.camera_half_fov_rad) continue;
    BeaconObservation b = exact;
    b.distance_m += rng_.normal(0.0, params_.distance_noise_frac * exact.distance_m);
    b.bearing_rad = normalize_angle_rad(b.bearing_rad + rng_.normal(0.0, params_.bearing_noise_rad));
    f.observations.beacons.push_back(b);
  }
  if (params_.see_goals) {
    for (TeamGoal g : {TeamGoal::kTarget, TeamGoal::kOwn}) {
      const Vec2 rel = truth_.to_relative(landmarks_.goal_m(g));
      if (std::abs(normalize_angle_rad(rel.angle_rad() - pan)) > params_.camera_half_fov_rad) continue;
      GoalObservation o;
      o.goal = g;
      o.distance_m = rel.norm();
      o.bearing_rad = normalize_angle_rad(rel.angle_rad() + rng_.normal(0.0, params_.bearing_noise_rad));
      o.confidence = 700.0;
      f.observations.goals.push_back(o);
    }
  }
  f.truth = truth_;
  return f;
}

double position_error_m(const RobotPoseEstimate& e, const Pose2D& truth) {
  return std::hypot(e.x_m - truth.x_m, e.y_m - truth.y_m);
}

}  // namespace legged::robot::localisation::testing
