// Monte Carlo localisation with sensor resetting (Lenser & Veloso 2000,
// "Sensor resetting localization for poorly modelled mobile robots"; the
// CMU-99 method the seed report describes in section 2.2), with the running
// likelihood averages of Augmented MCL (Thrun et al., Probabilistic
// Robotics, 8.3.5) to notice a kidnap.
//
// REQUIRES: the team landmarks, MclParams, an RngStream (the robot's seeded
//           stream: all randomness comes from it), then per camera frame
//           odometry() and observe() (robot/localisation/localiser.h).
// PROVIDES: estimate(): the weighted mean (circular mean for the heading) of
//           the best particle cluster (particle_set.h) with a confidence
//           from its weight share and spread. The estimate follows one
//           mode: each observe() passes the last estimate, moved by the
//           odometry since, as best_cluster's tracked pose, so it changes
//           mode only when a rival cluster clearly outweighs it.
// Model:
//   - Start: particles uniform over the field and all headings.
//   - Motion: each particle moves by the odometry plus Gaussian noise of
//     sigma = frac * |motion| + min per call (translation and rotation),
//     and is clamped to the field rectangle.
//   - Measurement: per beacon, Gaussian likelihoods of the distance
//     (sigma = frac * d + min) and bearing; per goal, of the bearing only
//     (its distance is unreliable, seed 5.1). Each observation's likelihood
//     is exp(-z^2/2) mixed with an outlier floor, so it lies in (0, 1].
//   - Resampling: low-variance, when the effective sample size drops below
//     resample_below_ess_fraction * N or when particles are reset.
//   - Sensor resetting: with avg the weighted mean over particles of the
//     per-observation (geometric mean) likelihood, w_fast and w_slow its
//     exponential running averages, a fraction
//       clamp(max(1 - w_fast / (kidnap_ratio * w_slow),
//                 1 - w_fast / reset_threshold), 0, max_reset_fraction)
//     of the particles is replaced by poses drawn from the observation: a
//     point at the (noisy) measured distance around a seen beacon, facing
//     so the beacon lies at its (noisy) bearing; with only a goal seen and
//     reset_from_goals, a uniform position facing so the goal lies at its
//     bearing (without it, no reset: a goal's bearing alone does not say
//     where the robot is). The first
//     term is Augmented MCL's kidnap test with a dead band: it fires only
//     once the recent likelihood has sunk below kidnap_ratio of the long-
//     run one (the plain ratio 1 - w_fast / w_slow replaced a particle or
//     more in every frame where w_fast dipped below w_slow by noise: 620 of
//     1500 figure-eight frames, each draw a stray on a beacon's circle). The
//     second is Lenser & Veloso's absolute likelihood threshold.
//     sensor_resetting = false disables both.
// Deterministic for a given RngStream state.
#pragma once

#include <vector>

#include "common/core/rng.h"
#include "robot/localisation/mcl/particle_set.h"
#include "robot/localisation/localiser.h"

namespace legged::robot::localisation {

struct MclParams {
  int num_particles = 300;
  // Motion noise.
  double odometry_translation_frac = 0.3;
  double odometry_rotation_frac = 0.3;
  double odometry_translation_min_m = 0.008;  // per call (1/25 s)
  double odometry_rotation_min_rad = 0.015;
  // Sensor model.
  double beacon_distance_frac = 0.10;
  double beacon_distance_min_m = 0.05;
  double beacon_bearing_sigma_rad = 6.0 * kPi / 180.0;
  double goal_bearing_sigma_rad = 20.0 * kPi / 180.0;
  double outlier_likelihood = 0.02;
  // Resampling and sensor resetting.
  double resample_below_ess_fraction = 0.5;
  bool sensor_resetting = true;
  double alpha_slow = 0.02;
  double alpha_fast = 0.1;
  double kidnap_ratio = 0.5;     // reset once w_fast < kidnap_ratio * w_slow
  double reset_threshold = 0.1;  // ...or w_fast < reset_threshold
  double max_reset_fraction = 0.2;
  // Sensor resetting from a goal alone (a uniform position facing the goal)
  // carries no position information: near the own goal, where the goalie
  // sees only the goal, it scattered a good cloud over the field (loc-eval
  // chase). Off by default; true restores it.
  bool reset_from_goals = false;
  ClusterParams cluster;
  double reset_pose_sigma_m = 0.02;  // spread around a reset() pose
  double reset_pose_sigma_rad = 0.03;
};

class MclLocaliser : public Localiser {
 public:
  MclLocaliser(const TeamLandmarks& landmarks, MclParams params, RngStream rng);

  void odometry(double dx_m, double dy_m, double dheading_rad) override;
  void observe(const LandmarkObservations& observations) override;
  RobotPoseEstimate estimate() const override;
  void reset(const Pose2D& pose_team) override;
  void reset_unknown() override { reset_uniform(); }

  // Spreads the particles uniformly (no prior).
  void reset_uniform();
  const std::vector<Particle>& particles() const { return particles_; }
  // The fraction of particles the last observe() replaced.
  double last_reset_fraction() const { return last_reset_fraction_; }
  const char* last_update_name() const override { return last_reset_fraction_ > 0.0 ? "reset" : "none"; }

 private:
  // The likelihood of the observations at each particle into weights;
  // returns the weighted mean per-observation likelihood.
  double weigh(const LandmarkObservations& observations);
  // weigh(), the running likelihood averages, resampling and sensor resetting.
  void weigh_and_reset(const LandmarkObservations& observations);
  bool draw_from_observation(const LandmarkObservations& observations, Particle* out);
  Particle uniform_particle();
  void clamp_to_field(Particle* p) const;
  ClusterEstimate cluster() const;

  TeamLandmarks landmarks_;
  MclParams params_;
  RngStream rng_;
  std::vector<Particle> particles_;
  std::vector<double> scratch_log_likelihood_;
  double w_slow_ = -1.0;  // < 0: no observation yet
  double w_fast_ = -1.0;
  double last_reset_fraction_ = 0.0;
  // The mode the estimate follows (particle_set.h best_cluster's tracked
  // pose): the last observe()'s estimate, moved by odometry since; none
  // after reset_uniform() until the first observe().
  bool tracking_ = false;
  Pose2D tracked_;
  mutable bool estimate_dirty_ = true;
  mutable RobotPoseEstimate cached_estimate_;
};

}  // namespace legged::robot::localisation
