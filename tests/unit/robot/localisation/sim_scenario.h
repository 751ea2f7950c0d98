// A small simulated scenario for the localiser tests: the default field
// (FieldModel defaults), a robot driven along a scripted path in the team
// frame, a head panning side to side, and per frame the beacons inside the
// camera's horizontal field of view with exact distance/bearing plus seeded
// Gaussian noise, and the odometry the robot reports with seeded noise.
#pragma once

#include <cstdint>

#include "common/core/rng.h"
#include "common/field/field_model.h"
#include "robot/localisation/localiser.h"

namespace legged::robot::localisation::testing {

struct SimParams {
  uint64_t seed = 1;
  bool attacks_yellow = true;
  double distance_noise_frac = 0.03;           // sigma, of the true distance
  double bearing_noise_rad = 2.0 * kPi / 180;  // sigma
  double odometry_noise_frac = 0.1;            // sigma of the reported motion, of its size
  double camera_half_fov_rad = 28.8 * kPi / 180;
  double pan_amplitude_rad = 80.0 * kPi / 180;
  int pan_period_frames = 60;
  double beacon_cf = 800.0;
  bool see_goals = false;
};

struct Motion {
  double dx_m = 0.0, dy_m = 0.0, dheading_rad = 0.0;
};

struct SimFrame {
  Motion reported;  // odometry with noise
  LandmarkObservations observations;
  Pose2D truth;
};

// The exact observation of a beacon from a pose.
BeaconObservation exact_beacon(const TeamLandmarks& landmarks, const Pose2D& robot, int index,
                               double confidence = 800.0);

// The scripted path: a circle of radius 0.6 m about the centre spot,
// counter-clockwise at 0.25 m/s (0.01 m per 1/25 s frame), starting at
// kPathStart.
constexpr Pose2D kPathStart{0.6, 0.0, kPi / 2};
Motion scripted_motion(int frame);

class Scenario {
 public:
  explicit Scenario(SimParams params = SimParams());
  const TeamLandmarks& landmarks() const { return landmarks_; }
  const Pose2D& truth() const { return truth_; }
  // Moves the robot by `motion` (exactly), then looks.
  SimFrame step(const Motion& motion);
  // The referee (or a collision) moves the robot without odometry.
  void kidnap(const Pose2D& to) { truth_ = to; }

 private:
  SimParams params_;
  FieldModel field_;
  TeamLandmarks landmarks_;
  RngStream rng_;
  Pose2D truth_ = kPathStart;
  int frame_ = 0;
};

double position_error_m(const RobotPoseEstimate& e, const Pose2D& truth);

}  // namespace legged::robot::localisation::testing
