// The seed's localisation (report sections 5.1-5.3): dead reckoning,
// triangulation from two landmarks seen while stationary, the single-beacon
// nudge, and goal-heading correction near a goal.
//
// REQUIRES: the team landmarks (make_team_landmarks), SeedLocaliserParams,
//           then per camera frame odometry() and observe() (robot/localisation/localiser.h).
// PROVIDES: estimate() (team frame) with the robot confidence factor.
// Rules, in the order observe() applies them each frame:
//   1. The confidence decays by params.confidence_decay_per_frame (the seed
//      decays every confidence factor after every camera frame).
//   2. Beacons seen this frame enter the stationary-landmark array (one
//      entry per beacon, the newest replacing an older one). odometry()
//      clears the array as soon as any component is non-zero. Goals never
//      enter it (their distance is unreliable).
//   3. With two or more entries, the pose is triangulated from the two with
//      the highest confidence; the confidence becomes the lower of theirs.
//   4. Otherwise each beacon seen nudges x, y toward the point at the
//      measured distance from the beacon on the line to the estimate, with
//      r = beacon_rate(BeaconCF, CurrentCF), and the heading toward the one
//      that puts the beacon at its measured bearing (blend_heading_rad).
//      The confidence becomes CurrentCF (1 - r) + BeaconCF r.
//   5. A goal corrects the heading only, and only near a goal: when the
//      estimate is within params.near_goal_m of that goal's mouth centre or
//      the goal's (obstruction-guessed) box spans at least
//      params.goal_fills_image_fraction of the image width. Far from a goal
//      only beacons are used. x, y and the confidence are never changed by
//      a goal.
// Beyond the seed (SeedLocaliserParams, defaults on; seed_only() turns
// every one off and gives the report's rules exactly):
//   3'. Triangulation uses the highest-confidence pair that is well
//      conditioned and consistent (triangulation.h: bearing separation at
//      least triangulation_min_separation_rad, distance and bearing
//      residuals within their limits) and, while the estimate is trusted
//      (confidence >= beacon_gate.min_confidence), lands within
//      triangulation_max_jump_m of it. No such pair: rule 4 instead.
//   4'. A beacon inconsistent with the trusted estimate (seed_update.h,
//      landmark_consistent with beacon_gate) is not used for the nudge.
//   5'. Likewise a goal whose bearing disagrees by more than
//      goal_gate_bearing_rad with the trusted estimate.
//   6'. clamp_to_field: x, y are kept inside the field rectangle (the walls
//      hold the body; odometry walking "through" a wall is a lie).
// frame_stats() says what the last observe() refused.
// Deterministic; no randomness.
#pragma once

#include <vector>

#include "robot/localisation/localiser.h"
#include "robot/localisation/seed/seed_update.h"
#include "robot/localisation/seed/triangulation.h"

namespace legged::robot::localisation {

struct SeedLocaliserParams {
  // Per camera frame: ~0.9 s half-life at 25 Hz, so a confident estimate
  // (1000) falls below the 600 threshold of the conservative rate after
  // about 17 unsupported frames. The seed gives no number.
  double confidence_decay_per_frame = 0.97;
  // "Near a goal": a bit beyond the penalty region (0.65 m deep), where the
  // beacons behind the goal line leave the camera's view.
  double near_goal_m = 0.9;
  double goal_fills_image_fraction = 0.75;
  int image_width_px = 88;  // DESIGN section 8 (medium resolution)
  double camera_hfov_rad = 57.6 * kPi / 180.0;
  double initial_confidence = 1000.0;  // after reset()

  // Beyond the seed (rules 3'-5' above). The figures are loc-eval's
  // (docs/localisation.md): two beacons in one image are 10-45 degrees
  // apart; below ~25 degrees the fix moves by over twice the distance error.
  double triangulation_min_separation_rad = 25.0 * kPi / 180.0;
  double triangulation_max_distance_residual_m = 0.15;
  double triangulation_max_bearing_residual_rad = 10.0 * kPi / 180.0;
  double triangulation_max_jump_m = 0.3;
  LandmarkGate beacon_gate{300.0, 0.3, 0.2, 30.0 * kPi / 180.0};
  double goal_gate_bearing_rad = 30.0 * kPi / 180.0;
  bool clamp_to_field = true;

  // The report's rules only: every improvement above off.
  static SeedLocaliserParams seed_only();
};

// What the last observe() refused (the improvements beyond the seed).
struct SeedFrameStats {
  int triangulations_refused = 0;  // pairs tried and refused
  int beacons_gated = 0;
  int goals_gated = 0;
};

// What the last observe() did (for tests and monitors).
enum class SeedUpdate { kNone, kTriangulation, kSingleBeacon, kGoalHeading };

class SeedLocaliser : public Localiser {
 public:
  explicit SeedLocaliser(const TeamLandmarks& landmarks, SeedLocaliserParams params = SeedLocaliserParams());

  void odometry(double dx_m, double dy_m, double dheading_rad) override;
  void observe(const LandmarkObservations& observations) override;
  RobotPoseEstimate estimate() const override;
  void reset(const Pose2D& pose_team) override;
  // The field centre facing the target goal, confidence 0: the first
  // landmarks move it at the full rate (seed 5.1: rate 1 below 600).
  void reset_unknown() override;

  struct StationaryLandmark {
    int beacon_index = -1;
    LandmarkFix fix;
    double confidence = 0.0;
  };
  const std::vector<StationaryLandmark>& stationary_landmarks() const { return stationary_; }
  SeedUpdate last_update() const { return last_update_; }
  const char* last_update_name() const override;
  const SeedFrameStats& frame_stats() const { return stats_; }
  const SeedLocaliserParams& params() const { return params_; }
  // Whether a goal observation would count as "near" (rule 5).
  bool near_goal(const GoalObservation& goal) const;

 private:
  void remember_stationary(const BeaconObservation& b);
  bool triangulate_from_array();
  // The fix from a and b if the improvements allow it (rule 3').
  std::optional<Pose2D> checked_fix(const StationaryLandmark& a, const StationaryLandmark& b) const;
  void single_beacon_update(const BeaconObservation& b);
  void goal_heading_update(const GoalObservation& g);
  void keep_on_field();

  TeamLandmarks landmarks_;
  SeedLocaliserParams params_;
  Pose2D pose_;
  double confidence_ = 0.0;
  std::vector<StationaryLandmark> stationary_;
  SeedUpdate last_update_ = SeedUpdate::kNone;
  SeedFrameStats stats_;
};

}  // namespace legged::robot::localisation
