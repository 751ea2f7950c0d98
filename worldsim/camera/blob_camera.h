// The fast camera mode: synthesised colour blobs.
//
// REQUIRES: the field, the robot model (camera size and field of view, head
//           geometry), and a Scene: every robot's body pose and head angles
//           and the ball position.
// PROVIDES: for one robot, the blobs its 88x60 camera would see of the
//           ball, the beacons' two bands, the goals and the robots' uniform
//           patches, with occlusion: objects are drawn far to near into a
//           label buffer, so a nearer object hides what is behind it, and
//           each visible object part becomes one blob (colour, bounding box,
//           pixel count, centroid). Also the label buffer itself, for tests
//           and for the image camera (image_camera.h).
//
// Pure and deterministic; no noise in this mode.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "common/core/camera_geometry.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "worldsim/camera/rasteriser.h"
#include "worldsim/camera/scene_geometry.h"

namespace legged::worldsim {

// A camera in the field frame (z up): position and the rotation from
// camera axes (x right, y down, z along the optical axis) to field axes.
struct CameraPose {
  Vec3 position_m;
  Mat3 camera_to_field;
};

struct SceneRobot {
  RobotId id;
  Pose2D pose;
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  bool on_field = true;
  double head_roll_rad = 0.0;  // the simulated head has no roll joint; views may set one
};

struct Scene {
  Vec2 ball_m;
  std::array<SceneRobot, kMaxRobots> robots;
};

// The camera pose of a robot from its body pose and head angles, by
// common/core/camera_geometry.h's head model.
CameraPose camera_pose_for(const SceneRobot& robot, const RobotModel& model);

// Label image: one ColourClass per pixel, row-major, width x height.
struct LabelImage {
  int width = 0;
  int height = 0;
  std::vector<ColourClass> labels;
  ColourClass at(int x, int y) const { return labels[static_cast<size_t>(y) * width + x]; }
};

// Draw order (painter's algorithm, far to near): the carpet; then the
// beacons and goal walls by distance; then the border walls (convex, so seen
// from inside they never hide each other); then the ball and the robots by
// distance to their nearest surface. A goal wall whose plane separates the
// camera from a ball lying in that goal is drawn just after the ball.
// Blobs are listed by object (carpet, border, yellow goal, blue goal,
// beacons 0..5, ball, robots by wire id), then by colour class; pixels left
// unclassified (background, robot bodies) form no blob.
class BlobCamera {
 public:
  // field and model must outlive the camera.
  BlobCamera(const FieldModel& field, const RobotModel& model);

  // Draws the scene as robot `viewer` sees it (the viewer's own body is not drawn).
  LabelImage render_labels(const Scene& scene, int viewer_wire_id) const;
  // Blobs of the visible objects, one per visible object part.
  BlobList render_blobs(const Scene& scene, int viewer_wire_id) const;
  // The drawn canvas itself (object id and colour class per pixel): the
  // image camera (image_camera.h) paints its YUV image from it.
  Canvas render_canvas(const Scene& scene, int viewer_wire_id) const { return draw(scene, viewer_wire_id); }

 private:
  Canvas draw(const Scene& scene, int viewer_wire_id) const;

  const FieldModel& field_;
  const RobotModel& model_;
  PinholeModel pinhole_;
  StaticScene static_scene_;
};

}  // namespace legged::worldsim
