// The seed's update arithmetic (report sections 5.2 and 5.3) as pure
// functions, shared by the robot pose, the ball and the goal heading
// updates so each rule lives in one place.
//
// Confidences are the seed's confidence factors, 0..1000. Angles are
// radians in (-pi, pi]; the seed wrote its pseudo-code in degrees.
#pragma once

#include <optional>

#include "common/core/geometry.h"
#include "robot/localisation/localiser.h"

namespace legged::robot::localisation {

// The seed's conservatism: 0.4 when the current confidence exceeds 600,
// else 1 (section 5.2).
double nudge_rate(double current_cf);

// BeaconRate = BeaconCF * rate / (BeaconCF + CurrentCF).
// The report prints the denominator as "BeaconCF x CurrentCF", which cannot
// be meant: with confidences in the hundreds the rate would be ~1e-3 and
// could not reach 1 when the current confidence is low. With the sum the
// rate is a proper weight in [0, rate] <= 1, equal to `rate` when the
// current confidence is 0 and rate/2 when both are equal. Both confidences
// are clamped to 0..1000; returns 0 when both are 0.
double beacon_rate(double observed_cf, double current_cf);

// x_new = x_cur * (1 - r) + x_tmp * r, componentwise.
Vec2 blend_position(const Vec2& current, const Vec2& perceived, double r);

// The seed's heading blend with its wrap-around rule (section 5.2):
//   if cur - tmp >= 180: tmp += 360; else if tmp - cur >= 180: cur += 360;
//   new = cur * (1 - r) + tmp * r, wrapped back into (-180, 180].
double blend_heading_rad(double current_rad, double perceived_rad, double r);

// The robot position perceived from one landmark (section 5.1, Figure 8):
// the point at `distance_m` from the landmark on the line from the landmark
// to the current estimate, on the estimate's side. Empty when the estimate
// sits on the landmark (no line).
std::optional<Vec2> perceived_position_from_landmark(const Vec2& landmark, double distance_m, const Vec2& current);

// The heading that makes a landmark at `landmark` appear at `bearing_rad`
// from a robot standing at `position`.
double perceived_heading_rad(const Vec2& landmark, const Vec2& position, double bearing_rad);

// Beyond the seed: outlier gating of a single-landmark update against the
// current estimate. A sighting is consistent when its distance lies within
// distance_frac * expected + distance_min_m of the distance the estimate
// predicts and its bearing within bearing_rad of the predicted bearing.
// The gate applies only while the estimate is trusted (its confidence at
// least min_confidence): an estimate that keeps being contradicted is not
// confirmed, its confidence decays below min_confidence and the
// sightings are let in again (that is how a kidnap is recovered from).
struct LandmarkGate {
  double min_confidence = 1e9;  // default: never gate (the seed's rule)
  double distance_frac = 0.3;
  double distance_min_m = 0.2;
  double bearing_rad = 0.5;
};
bool landmark_consistent(const Vec2& landmark, double distance_m, double bearing_rad, const Pose2D& estimate,
                         double estimate_confidence, const LandmarkGate& gate);

// A goal blob's bounding box after the seed's obstruction guess (5.3):
// unobstructed, the height is about half the width; a box lower than that
// has its height extended to width/2, otherwise its width is extended to
// 2*height, toward the image edge it abuts (the goal continues past it).
struct GoalBoxGuess {
  double width_px = 0.0;
  double height_px = 0.0;
  // How far the box centre moved horizontally, +right in the image (pixels).
  double centre_shift_px = 0.0;
};
GoalBoxGuess guess_unobstructed_goal_box(int width_px, int height_px, ImageEdge edge);

// GoalCF recomputed on the guessed box: GoalCF = 1000 mass / (w h), so the
// pixel mass measured on the raw box is spread over the larger guessed area.
// Unknown boxes (0 px) return `raw_cf` unchanged.
double obstruction_corrected_goal_cf(double raw_cf, int width_px, int height_px, ImageEdge edge);

}  // namespace legged::robot::localisation
