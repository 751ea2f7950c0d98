#include "robot/localisation/mcl/mcl_localiser.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::localisation {
namespace {

bool usable_beacon(const BeaconObservation& b) {
  return b.beacon_index >= 0 && b.beacon_index < 6 && b.distance_m > 0.0 && b.confidence > 0.0;
}

}  // namespace

MclLocaliser::MclLocaliser(const TeamLandmarks& landmarks, MclParams params, RngStream rng)
    : landmarks_(landmarks), params_(params), rng_(rng) {
  params_.num_particles = std::max(1, params_.num_particles);
  reset_uniform();
}

Particle MclLocaliser::uniform_particle() {
  Particle p;
  p.x_m = rng_.uniform(-landmarks_.half_length_m, landmarks_.half_length_m);
  p.y_m = rng_.uniform(-landmarks_.half_width_m, landmarks_.half_width_m);
  p.heading_rad = rng_.uniform(-kPi, kPi);
  p.weight = 1.0 / params_.num_particles;
  return p;
}

void MclLocaliser::reset_uniform() {
  particles_.assign(params_.num_particles, Particle());
  for (Particle& p : particles_) p = uniform_particle();
  w_slow_ = w_fast_ = -1.0;
  tracking_ = false;
  estimate_dirty_ = true;
}

void MclLocaliser::reset(const Pose2D& pose_team) {
  particles_.assign(params_.num_particles, Particle());
  for (Particle& p : particles_) {
    p.x_m = pose_team.x_m + rng_.normal(0.0, params_.reset_pose_sigma_m);
    p.y_m = pose_team.y_m + rng_.normal(0.0, params_.reset_pose_sigma_m);
    p.heading_rad = normalize_angle_rad(pose_team.heading_rad + rng_.normal(0.0, params_.reset_pose_sigma_rad));
    p.weight = 1.0 / params_.num_particles;
    clamp_to_field(&p);
  }
  w_slow_ = w_fast_ = -1.0;
  tracking_ = true;
  tracked_ = pose_team;
  estimate_dirty_ = true;
}

void MclLocaliser::clamp_to_field(Particle* p) const {
  p->x_m = std::clamp(p->x_m, -landmarks_.half_length_m, landmarks_.half_length_m);
  p->y_m = std::clamp(p->y_m, -landmarks_.half_width_m, landmarks_.half_width_m);
}

void MclLocaliser::odometry(double dx_m, double dy_m, double dheading_rad) {
  const double sigma_t =
      params_.odometry_translation_frac * std::hypot(dx_m, dy_m) + params_.odometry_translation_min_m;
  const double sigma_r = params_.odometry_rotation_frac * std::abs(dheading_rad) + params_.odometry_rotation_min_rad;
  for (Particle& p : particles_) {
    const double dx = dx_m + rng_.normal(0.0, sigma_t);
    const double dy = dy_m + rng_.normal(0.0, sigma_t);
    const double dh = dheading_rad + rng_.normal(0.0, sigma_r);
    const double c = std::cos(p.heading_rad), s = std::sin(p.heading_rad);
    p.x_m += c * dx - s * dy;
    p.y_m += s * dx + c * dy;
    p.heading_rad = normalize_angle_rad(p.heading_rad + dh);
    clamp_to_field(&p);
  }
  if (tracking_) {
    tracked_ = tracked_.moved_by(dx_m, dy_m, dheading_rad);
    tracked_.x_m = std::clamp(tracked_.x_m, -landmarks_.half_length_m, landmarks_.half_length_m);
    tracked_.y_m = std::clamp(tracked_.y_m, -landmarks_.half_width_m, landmarks_.half_width_m);
  }
  estimate_dirty_ = true;
}

double MclLocaliser::weigh(const LandmarkObservations& observations) {
  const double eps = std::clamp(params_.outlier_likelihood, 0.0, 1.0);
  scratch_log_likelihood_.assign(particles_.size(), 0.0);
  double total_w = 0.0, avg = 0.0, max_ll = -1e300;
  int count = 0;
  for (const BeaconObservation& b : observations.beacons) count += usable_beacon(b) ? 1 : 0;
  for (const GoalObservation& g : observations.goals) count += g.confidence > 0.0 ? 1 : 0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Particle& p = particles_[i];
    double ll = 0.0;
    for (const BeaconObservation& b : observations.beacons) {
      if (!usable_beacon(b)) continue;
      const Vec2 rel = landmarks_.beacons_m[b.beacon_index] - Vec2{p.x_m, p.y_m};
      const double expected_d = rel.norm();
      const double sigma_d = params_.beacon_distance_frac * b.distance_m + params_.beacon_distance_min_m;
      const double zd = (b.distance_m - expected_d) / sigma_d;
      const double zb =
          normalize_angle_rad(b.bearing_rad - (rel.angle_rad() - p.heading_rad)) / params_.beacon_bearing_sigma_rad;
      ll += std::log((1.0 - eps) * std::exp(-0.5 * (zd * zd + zb * zb)) + eps);
    }
    for (const GoalObservation& g : observations.goals) {
      if (g.confidence <= 0.0) continue;
      const Vec2 rel = landmarks_.goal_m(g.goal) - Vec2{p.x_m, p.y_m};
      const double zb =
          normalize_angle_rad(g.bearing_rad - (rel.angle_rad() - p.heading_rad)) / params_.goal_bearing_sigma_rad;
      ll += std::log((1.0 - eps) * std::exp(-0.5 * zb * zb) + eps);
    }
    scratch_log_likelihood_[i] = ll;
    max_ll = std::max(max_ll, ll);
    total_w += p.weight;
    avg += p.weight * std::exp(ll / std::max(count, 1));
  }
  avg = total_w > 0 ? avg / total_w : 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight *= std::exp(scratch_log_likelihood_[i] - max_ll);
    sum += particles_[i].weight;
  }
  for (Particle& p : particles_) p.weight = sum > 0 ? p.weight / sum : 1.0 / particles_.size();
  return avg;
}

void MclLocaliser::observe(const LandmarkObservations& observations) {
  last_reset_fraction_ = 0.0;
  bool any = false;
  for (const BeaconObservation& b : observations.beacons) any = any || usable_beacon(b);
  for (const GoalObservation& g : observations.goals) any = any || g.confidence > 0.0;
  if (any) weigh_and_reset(observations);
  // Once per frame the followed mode moves to this frame's estimate.
  const ClusterEstimate c = cluster();
  tracked_ = c.pose;
  tracking_ = true;
  cached_estimate_ = {c.pose.x_m, c.pose.y_m, c.pose.heading_rad, c.confidence};
  estimate_dirty_ = false;
}

void MclLocaliser::weigh_and_reset(const LandmarkObservations& observations) {
  const double avg = weigh(observations);
  if (w_slow_ < 0) {
    w_slow_ = w_fast_ = avg;
  } else {
    w_slow_ += params_.alpha_slow * (avg - w_slow_);
    w_fast_ += params_.alpha_fast * (avg - w_fast_);
  }
  double fraction = 0.0;
  if (params_.sensor_resetting) {
    const double kidnap = w_slow_ > 0 ? 1.0 - w_fast_ / (params_.kidnap_ratio * w_slow_) : 0.0;
    const double threshold = params_.reset_threshold > 0 ? 1.0 - w_fast_ / params_.reset_threshold : 0.0;
    fraction = std::clamp(std::max(kidnap, threshold), 0.0, params_.max_reset_fraction);
  }
  const int n = static_cast<int>(particles_.size());
  const int replace = static_cast<int>(std::floor(fraction * n));
  if (replace > 0 || effective_sample_size(particles_) < params_.resample_below_ess_fraction * n) {
    particles_ = low_variance_resample(particles_, rng_);
  }
  int replaced = 0;
  for (int k = 0; k < replace; ++k) {
    Particle drawn;
    if (!draw_from_observation(observations, &drawn)) break;
    particles_[rng_.below(static_cast<uint64_t>(n))] = drawn;
    ++replaced;
  }
  last_reset_fraction_ = static_cast<double>(replaced) / n;
  estimate_dirty_ = true;
}

bool MclLocaliser::draw_from_observation(const LandmarkObservations& observations, Particle* out) {
  double total_cf = 0.0;
  for (const BeaconObservation& b : observations.beacons) total_cf += usable_beacon(b) ? b.confidence : 0.0;
  out->weight = 1.0 / params_.num_particles;
  if (total_cf > 0.0) {
    double pick = rng_.uniform() * total_cf;
    const BeaconObservation* chosen = nullptr;
    for (const BeaconObservation& b : observations.beacons) {
      if (!usable_beacon(b)) continue;
      chosen = &b;
      pick -= b.confidence;
      if (pick < 0) break;
    }
    const Vec2 beacon = landmarks_.beacons_m[chosen->beacon_index];
    const double sigma_d = params_.beacon_distance_frac * chosen->distance_m + params_.beacon_distance_min_m;
    // Retry for a point inside the field: beacons stand outside the border,
    // so part of each circle is off the field.
    for (int attempt = 0; attempt < 16; ++attempt) {
      const double d = std::max(0.0, chosen->distance_m + rng_.normal(0.0, sigma_d));
      const Vec2 p = beacon + Vec2::from_polar(d, rng_.uniform(-kPi, kPi));
      if (std::abs(p.x) > landmarks_.half_length_m || std::abs(p.y) > landmarks_.half_width_m) continue;
      const double b = chosen->bearing_rad + rng_.normal(0.0, params_.beacon_bearing_sigma_rad);
      *out = {p.x, p.y, normalize_angle_rad((beacon - p).angle_rad() - b), out->weight};
      return true;
    }
    return false;
  }
  if (!params_.reset_from_goals) return false;
  for (const GoalObservation& g : observations.goals) {
    if (g.confidence <= 0.0) continue;
    Particle p = uniform_particle();
    const double b = g.bearing_rad + rng_.normal(0.0, params_.goal_bearing_sigma_rad);
    p.heading_rad = normalize_angle_rad((landmarks_.goal_m(g.goal) - Vec2{p.x_m, p.y_m}).angle_rad() - b);
    *out = p;
    return true;
  }
  return false;
}

ClusterEstimate MclLocaliser::cluster() const {
  return best_cluster(particles_, landmarks_.half_length_m, landmarks_.half_width_m, params_.cluster,
                      tracking_ ? &tracked_ : nullptr);
}

RobotPoseEstimate MclLocaliser::estimate() const {
  if (estimate_dirty_) {
    const ClusterEstimate c = cluster();
    cached_estimate_ = {c.pose.x_m, c.pose.y_m, c.pose.heading_rad, c.confidence};
    estimate_dirty_ = false;
  }
  return cached_estimate_;
}

}  // namespace legged::robot::localisation
