// The blob camera's scene as planar faces in the field frame (z up).
//
// REQUIRES: the FieldModel and RobotModel.
// PROVIDES: the static faces (carpet, goal floors, border walls, goal box
//           walls) built once, and per-render faces for the beacons (each
//           drawn as a camera-facing rectangle: base, bottom band, top band)
//           and the robots (a box with the uniform band, back faces culled).
//           Every face carries its colour class and an object id, so the
//           camera can form one blob per visible (object, colour).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/camera_geometry.h"
#include "common/core/colour_class.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"

namespace legged::worldsim {

// Object ids in the object buffer; 0 is "nothing drawn".
namespace object_id {
constexpr uint8_t kNone = 0;
constexpr uint8_t kCarpet = 1;
constexpr uint8_t kBorder = 2;
constexpr uint8_t kYellowGoal = 3;
constexpr uint8_t kBlueGoal = 4;
constexpr uint8_t kFirstBeacon = 5;  // + beacon index 0..5
constexpr uint8_t kBall = 11;
constexpr uint8_t kFirstRobot = 12;  // + wire id 0..5
constexpr int kCount = 18;
}  // namespace object_id

struct Face {
  std::array<Vec3, 4> corners_m;
  ColourClass colour = ColourClass::kUnclassified;
  uint8_t object = object_id::kNone;
  // Set by make_face() (static faces, beacon bases); zero on faces that are
  // only drawn (beacon bands, robot faces).
  Vec3 centre_m;
  Vec3 normal;  // unit; sign arbitrary for two-sided faces
};

Face make_face(const std::array<Vec3, 4>& corners, ColourClass colour, uint8_t object);

struct StaticScene {
  std::vector<Vec3> carpet_m;      // the border polygon at z = 0 (convex, mouths closed)
  std::vector<Face> goal_floors;   // drawn as carpet
  std::vector<Face> goal_faces;    // back and side walls of both goals
  std::vector<Face> border_walls;  // white, wall_height_m high
};

StaticScene build_static_scene(const FieldModel& field);

// The three stacked rectangles of beacon `index`, facing the camera at
// camera_m (order: base, bottom band, top band); the base has its centre
// (the beacon's depth key) and normal, the bands neither.
std::array<Face, 3> beacon_faces(const FieldModel& field, int index, const Vec3& camera_m);

// The visible faces of a robot body seen from camera_m: for each side that
// faces the camera a dark lower part and the uniform band, plus the top if
// the camera is above it, without centres or normals. Appends to out;
// returns the number appended.
int robot_faces(const BodyDef& body, RobotId id, const Pose2D& pose, const Vec3& camera_m, std::vector<Face>* out);

// Distance from camera_m (horizontally) to the nearest point of a robot's
// footprint rectangle: the depth key for painter's ordering.
double robot_depth_m(const BodyDef& body, const Pose2D& pose, const Vec3& camera_m);

}  // namespace legged::worldsim
