// Particle-set operations for Monte Carlo localisation: low-variance
// resampling and the best-cluster estimate.
//
// Particles are team-frame poses with non-negative weights. Functions that
// read weights treat them as unnormalised; they never throw.
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "common/core/rng.h"

namespace legged::robot::localisation {

struct Particle {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double weight = 1.0;
};

// Low-variance (systematic) resampling (Thrun et al., Probabilistic
// Robotics, table 4.4): one uniform draw, then N equally spaced pointers
// into the cumulative weights. Output weights are 1/N. An all-zero set is
// returned unchanged with uniform weights.
std::vector<Particle> low_variance_resample(const std::vector<Particle>& in, RngStream& rng);

// Effective sample size 1 / sum(w_i^2) of the normalised weights.
double effective_sample_size(const std::vector<Particle>& particles);

struct ClusterParams {
  double cell_m = 0.5;  // grid cell for finding the densest region
  int heading_bins = 8;
  double radius_m = 0.35;                 // particles this close to a candidate's mean...
  double heading_window_rad = kPi / 4.0;  // ...and this close in heading form its cluster
  double confidence_spread_m = 0.25;      // spread at which confidence falls to 1/e
  // The heaviest cells seed this many candidate clusters; the heaviest
  // CLUSTER wins. One cell alone is a grid artefact: a good cloud that
  // straddles cell borders loses to a compact stray mode inside one cell.
  int candidate_cells = 4;
  // With a tracked pose (the last estimate moved by odometry), its cluster
  // is kept unless a rival cluster weighs more than switch_ratio times it:
  // the estimate changes mode only when the evidence clearly moved.
  double switch_ratio = 2.0;
};

struct ClusterEstimate {
  Pose2D pose;
  double weight_fraction = 0.0;  // of the total weight, in the cluster
  double spread_m = 0.0;         // weighted RMS distance from the cluster mean
  double confidence = 0.0;       // 1000 * weight_fraction * exp(-spread / confidence_spread)
};

// The weighted mean (circular mean for the heading) of the best cluster.
// Candidates: the means of the candidate_cells heaviest (x, y, heading)
// grid cells, and *tracked if given. A candidate's cluster is the particles
// within radius_m and heading_window_rad of it, re-centred once on their
// mean (one mean-shift step). The heaviest cluster wins, except that the
// tracked one is kept unless the heaviest outweighs it switch_ratio times.
// The grid covers [-half_length, half_length] x [-half_width, half_width];
// particles outside are binned in the edge cells.
ClusterEstimate best_cluster(const std::vector<Particle>& particles, double half_length_m, double half_width_m,
                             const ClusterParams& params, const Pose2D* tracked = nullptr);

}  // namespace legged::robot::localisation
