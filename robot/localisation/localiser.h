// The localiser interface shared by the seed's method (SeedLocaliser, seed
// report section 5) and Monte Carlo localisation with sensor resetting
// (MclLocaliser), plus the landmark observations they consume and the one
// place the field and team frames are converted.
//
// Frames (DESIGN section 5): everything a localiser sees and says is in the
// TEAM frame: origin at the centre spot, +x toward the goal the robot
// attacks (the target goal), +y to the left facing +x, heading
// counter-clockwise from +x in (-pi, pi]. The seed put its origin at the
// left corner of the own goal end; we keep the design's centre origin, which
// only shifts coordinates. Observations are body-frame polar measurements
// (+x forward, bearing counter-clockwise), which do not depend on the frame;
// only the goal identity (target/own) and the landmark positions do.
//
// REQUIRES (per camera frame, in this order):
//   odometry(dx_m, dy_m, dheading_rad): the motion since the last call, in
//     the robot frame at its start (the seed's 1/25 s feedback slices); call
//     it with zeros when the robot stood still.
//   observe(observations): this frame's landmarks, possibly none. Call it
//     once per camera frame even when nothing was seen: per-frame effects
//     (confidence decay) hang on it.
// PROVIDES: estimate(): the team-frame pose and a confidence 0..1000.
// reset(pose) places the robot (kick-off placement, a referee's re-place).
// reset_unknown() puts it down with no pose information at all (a robot
// placed by hand at a spot it is not told, as in the seed's challenges):
// the estimate then has confidence 0 until landmarks say where it is.
// Implementations are pure and deterministic (randomness from a seeded
// RngStream passed in as a seed), own no I/O and never throw.
#pragma once

#include <array>
#include <vector>

#include "common/core/geometry.h"
#include "common/field/field_model.h"

namespace legged::robot::localisation {

// The goal seen, named as the strategies name it.
enum class TeamGoal { kTarget, kOwn };

// Which image edge a blob abuts (seed 5.3: an obstructed goal is extended
// toward that edge).
enum class ImageEdge { kNone, kLeft, kRight, kTop, kBottom };

struct BeaconObservation {
  int beacon_index = -1;     // index into FieldModel::beacons()
  double distance_m = 0.0;   // ground distance from the body centre
  double bearing_rad = 0.0;  // body frame, counter-clockwise from forward
  double confidence = 0.0;   // BeaconCF, 0..1000
};

struct GoalObservation {
  TeamGoal goal = TeamGoal::kTarget;
  double distance_m = 0.0;   // unreliable (seed 5.1): never used for x, y
  double bearing_rad = 0.0;  // to the centre of the visible goal blob
  double confidence = 0.0;   // GoalCF on the raw bounding box, 0..1000
  int box_width_px = 0;      // bounding box; 0 = unknown (no correction)
  int box_height_px = 0;
  ImageEdge touches_edge = ImageEdge::kNone;
};

struct LandmarkObservations {
  std::vector<BeaconObservation> beacons;
  std::vector<GoalObservation> goals;  // at most one in practice
  bool empty() const { return beacons.empty() && goals.empty(); }
};

struct RobotPoseEstimate {
  double x_m = 0.0;  // team frame
  double y_m = 0.0;
  double heading_rad = 0.0;
  double confidence = 0.0;  // 0..1000
  Pose2D pose() const { return {x_m, y_m, heading_rad}; }
};

class Localiser {
 public:
  virtual ~Localiser() = default;
  virtual void odometry(double dx_m, double dy_m, double dheading_rad) = 0;
  virtual void observe(const LandmarkObservations& observations) = 0;
  virtual RobotPoseEstimate estimate() const = 0;
  virtual void reset(const Pose2D& pose_team) = 0;
  virtual void reset_unknown() = 0;
  // What the last observe() did, for monitors and evaluation traces (no
  // effect on the robot): the seed method's update rule ("triangulation",
  // "single_beacon", "goal_heading" or "none"), MCL's "reset" when sensor
  // resetting replaced particles, else "none". A static string.
  virtual const char* last_update_name() const = 0;
};

// The one field<->team conversion. Attacking yellow, the frames coincide;
// attacking blue, the team frame is the field frame turned by pi. The map is
// its own inverse, so the same call converts either way.
Pose2D convert_field_team(const Pose2D& pose, bool attacks_yellow);
Vec2 convert_field_team(const Vec2& point, bool attacks_yellow);

// The static landmarks in the team frame of one robot.
struct TeamLandmarks {
  std::array<Vec2, 6> beacons_m;  // same indices as FieldModel::beacons()
  Vec2 target_goal_m;             // goal-mouth centres
  Vec2 own_goal_m;
  double half_length_m = 1.5;
  double half_width_m = 1.0;
  Vec2 goal_m(TeamGoal g) const { return g == TeamGoal::kTarget ? target_goal_m : own_goal_m; }
};
TeamLandmarks make_team_landmarks(const FieldModel& field, bool attacks_yellow);

}  // namespace legged::robot::localisation
