// What object recognition reports for one camera image (seed section 4.2):
// the ball, at most one goal, the beacons and a robot of each team, each
// measured relative to the robot's neck and expressed in the body frame.
//
// Frames and units (DESIGN section 5, common/core/camera_geometry.h): the
// body frame has its origin on the ground below the body centre, +x forward,
// +y left, +z up. For every percept
//   - distance_m is the ground-projected distance from the neck joint to the
//     object's reference point,
//   - bearing_rad is counter-clockwise from body forward, seen from the neck
//     joint, in (-pi, pi],
//   - elevation_rad is the angle of the reference point above the neck
//     joint's horizontal plane,
//   - position_m is the reference point's ground projection in the body
//     frame (origin below the body centre), the form the world model needs.
// Reference points: the ball's centre; a beacon's axis; a goal's nearest
// visible bottom edge (roughly the goal mouth); a robot's nearest surface
// on the ray through its uniform patches' centroid.
// confidence is the seed's confidence factor (section 5.3), 0..1000.
#pragma once

#include <vector>

#include "common/core/geometry.h"
#include "common/core/robot_id.h"

namespace legged::robot {

struct ObjectPercept {
  bool seen = false;
  double distance_m = 0.0;
  double bearing_rad = 0.0;
  double elevation_rad = 0.0;
  Vec2 position_m;
  double confidence = 0.0;  // 0..1000
  int blob_index = -1;      // index into the BlobList it came from (-1: none)
};

struct BeaconPercept {
  ObjectPercept object;
  int beacon_index = -1;        // index into FieldModel::beacons()
  int partner_blob_index = -1;  // the non-pink band's blob
};

// A robot by its uniform (seed 4.3, robot/perception/robots/): at most one
// per team colour an image. camera_distance_m is the RRA's distance (camera
// to the nearest surface, horizontal), from_ir whether the IR range finder
// gave it; heading_from_camera_rad the uniform's horizontal angle off the
// optical axis (+ left). object holds the neck-relative measurement.
struct RobotPercept {
  ObjectPercept object;
  TeamColour team = TeamColour::kRed;
  double camera_distance_m = 0.0;
  double heading_from_camera_rad = 0.0;
  bool from_ir = false;
  int patches = 0;          // blobs kept above the noise floor
  double avg_pixels = 0.0;  // the distance curve's input
};

struct Percepts {
  ObjectPercept ball;
  // At most one of the two goals is seen (the seed's sanity check).
  ObjectPercept yellow_goal;
  ObjectPercept blue_goal;
  std::vector<BeaconPercept> beacons;
  std::vector<RobotPercept> robots;  // red first, then blue; at most one each
};

}  // namespace legged::robot
