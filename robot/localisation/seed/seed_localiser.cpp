#include "robot/localisation/seed/seed_localiser.h"

#include <algorithm>
#include <cmath>

#include "robot/localisation/seed/seed_update.h"

namespace legged::robot::localisation {
namespace {

bool valid_beacon(const BeaconObservation& b) {
  return b.beacon_index >= 0 && b.beacon_index < 6 && b.distance_m > 0.0 && b.confidence > 0.0;
}

}  // namespace

SeedLocaliserParams SeedLocaliserParams::seed_only() {
  SeedLocaliserParams p;
  p.triangulation_min_separation_rad = 0.0;
  p.triangulation_max_distance_residual_m = 1e9;
  p.triangulation_max_bearing_residual_rad = 1e9;
  p.triangulation_max_jump_m = 1e9;
  p.beacon_gate.min_confidence = 1e9;
  p.goal_gate_bearing_rad = 1e9;
  p.clamp_to_field = false;
  return p;
}

SeedLocaliser::SeedLocaliser(const TeamLandmarks& landmarks, SeedLocaliserParams params)
    : landmarks_(landmarks), params_(params) {
  reset(Pose2D());
  confidence_ = 0.0;  // unplaced until reset() says otherwise
}

void SeedLocaliser::reset(const Pose2D& pose_team) {
  pose_ = {pose_team.x_m, pose_team.y_m, normalize_angle_rad(pose_team.heading_rad)};
  confidence_ = params_.initial_confidence;
  stationary_.clear();
  last_update_ = SeedUpdate::kNone;
}

void SeedLocaliser::reset_unknown() {
  reset(Pose2D{});
  confidence_ = 0.0;
}

void SeedLocaliser::odometry(double dx_m, double dy_m, double dheading_rad) {
  if (dx_m == 0.0 && dy_m == 0.0 && dheading_rad == 0.0) return;
  // Moving invalidates the stationary landmarks (seed 5.1: moving them with
  // odometry accumulated too much error).
  stationary_.clear();
  pose_ = pose_.moved_by(dx_m, dy_m, dheading_rad);
  keep_on_field();
}

void SeedLocaliser::keep_on_field() {
  if (!params_.clamp_to_field) return;
  pose_.x_m = std::clamp(pose_.x_m, -landmarks_.half_length_m, landmarks_.half_length_m);
  pose_.y_m = std::clamp(pose_.y_m, -landmarks_.half_width_m, landmarks_.half_width_m);
}

RobotPoseEstimate SeedLocaliser::estimate() const { return {pose_.x_m, pose_.y_m, pose_.heading_rad, confidence_}; }

void SeedLocaliser::observe(const LandmarkObservations& observations) {
  confidence_ *= params_.confidence_decay_per_frame;
  last_update_ = SeedUpdate::kNone;
  stats_ = SeedFrameStats();
  for (const BeaconObservation& b : observations.beacons) {
    if (valid_beacon(b)) remember_stationary(b);
  }
  if (!triangulate_from_array()) {
    for (const BeaconObservation& b : observations.beacons) {
      if (valid_beacon(b)) single_beacon_update(b);
    }
  }
  for (const GoalObservation& g : observations.goals) {
    if (g.confidence <= 0.0 || !near_goal(g)) continue;
    const double predicted = pose_.to_relative(landmarks_.goal_m(g.goal)).angle_rad();
    if (confidence_ >= params_.beacon_gate.min_confidence &&
        std::abs(normalize_angle_rad(g.bearing_rad - predicted)) > params_.goal_gate_bearing_rad) {
      ++stats_.goals_gated;
      continue;
    }
    goal_heading_update(g);
  }
  keep_on_field();
}

void SeedLocaliser::remember_stationary(const BeaconObservation& b) {
  StationaryLandmark entry{b.beacon_index,
                           {landmarks_.beacons_m[b.beacon_index], b.distance_m, b.bearing_rad},
                           std::min(b.confidence, 1000.0)};
  for (StationaryLandmark& s : stationary_) {
    if (s.beacon_index == b.beacon_index) {
      s = entry;
      return;
    }
  }
  stationary_.push_back(entry);
}

std::optional<Pose2D> SeedLocaliser::checked_fix(const StationaryLandmark& a, const StationaryLandmark& b) const {
  if (!well_conditioned(a.fix, b.fix, params_.triangulation_min_separation_rad)) return std::nullopt;
  const std::optional<Pose2D> pose = triangulate(a.fix, b.fix);
  if (!pose) return std::nullopt;
  const TriangulationResiduals res = triangulation_residuals(a.fix, b.fix, *pose);
  if (res.distance_m > params_.triangulation_max_distance_residual_m ||
      res.bearing_rad > params_.triangulation_max_bearing_residual_rad) {
    return std::nullopt;
  }
  if (confidence_ >= params_.beacon_gate.min_confidence &&
      (pose->position() - pose_.position()).norm() > params_.triangulation_max_jump_m) {
    return std::nullopt;
  }
  return pose;
}

bool SeedLocaliser::triangulate_from_array() {
  if (stationary_.size() < 2) return false;
  std::vector<const StationaryLandmark*> by_cf;
  for (const StationaryLandmark& s : stationary_) by_cf.push_back(&s);
  std::stable_sort(by_cf.begin(), by_cf.end(), [](const StationaryLandmark* a, const StationaryLandmark* b) {
    return a->confidence > b->confidence;
  });
  // The seed takes the two most confident; beyond it, the most confident
  // pair the checks accept (pairs in order of their lower confidence).
  for (size_t j = 1; j < by_cf.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      const std::optional<Pose2D> pose = checked_fix(*by_cf[i], *by_cf[j]);
      if (!pose) {
        ++stats_.triangulations_refused;
        continue;
      }
      pose_ = *pose;
      confidence_ = std::min(by_cf[i]->confidence, by_cf[j]->confidence);
      last_update_ = SeedUpdate::kTriangulation;
      return true;
    }
  }
  return false;
}

void SeedLocaliser::single_beacon_update(const BeaconObservation& b) {
  const Vec2 beacon = landmarks_.beacons_m[b.beacon_index];
  if (!landmark_consistent(beacon, b.distance_m, b.bearing_rad, pose_, confidence_, params_.beacon_gate)) {
    ++stats_.beacons_gated;
    return;
  }
  const std::optional<Vec2> perceived = perceived_position_from_landmark(beacon, b.distance_m, pose_.position());
  if (!perceived) return;
  const double r = beacon_rate(b.confidence, confidence_);
  const Vec2 p = blend_position(pose_.position(), *perceived, r);
  // The heading that shows the beacon at its measured bearing from the
  // perceived position (collinear with the estimate, so the same line).
  const double h_tmp = perceived_heading_rad(beacon, *perceived, b.bearing_rad);
  pose_ = {p.x, p.y, blend_heading_rad(pose_.heading_rad, h_tmp, r)};
  confidence_ = std::clamp(confidence_ * (1.0 - r) + std::min(b.confidence, 1000.0) * r, 0.0, 1000.0);
  last_update_ = SeedUpdate::kSingleBeacon;
}

bool SeedLocaliser::near_goal(const GoalObservation& goal) const {
  if ((landmarks_.goal_m(goal.goal) - pose_.position()).norm() <= params_.near_goal_m) return true;
  if (goal.box_width_px <= 0) return false;
  const GoalBoxGuess box = guess_unobstructed_goal_box(goal.box_width_px, goal.box_height_px, goal.touches_edge);
  return box.width_px >= params_.goal_fills_image_fraction * params_.image_width_px;
}

void SeedLocaliser::goal_heading_update(const GoalObservation& g) {
  // Aim at the guessed unobstructed goal centre: a box extended toward an
  // image edge moves its centre that way (+right in the image = clockwise).
  const GoalBoxGuess box = guess_unobstructed_goal_box(g.box_width_px, g.box_height_px, g.touches_edge);
  const double rad_per_px = params_.camera_hfov_rad / params_.image_width_px;
  const double bearing = g.bearing_rad - box.centre_shift_px * rad_per_px;
  const double cf = obstruction_corrected_goal_cf(g.confidence, g.box_width_px, g.box_height_px, g.touches_edge);
  const double h_tmp = perceived_heading_rad(landmarks_.goal_m(g.goal), pose_.position(), bearing);
  pose_.heading_rad = blend_heading_rad(pose_.heading_rad, h_tmp, beacon_rate(cf, confidence_));
  last_update_ = SeedUpdate::kGoalHeading;
}

const char* SeedLocaliser::last_update_name() const {
  switch (last_update_) {
    case SeedUpdate::kNone:
      return "none";
    case SeedUpdate::kTriangulation:
      return "triangulation";
    case SeedUpdate::kSingleBeacon:
      return "single_beacon";
    case SeedUpdate::kGoalHeading:
      return "goal_heading";
  }
  return "none";
}

}  // namespace legged::robot::localisation
