// Test helper: renders spheres and vertical cylinders (ball, beacon bands)
// into blobs through common/core/camera_geometry.h, the camera model the
// world uses. Each pixel is sampled at its centre and shows the nearest
// object hit; each object with visible pixels becomes one blob (bbox,
// pixel count, centroid in pixel-index units), as the world's fast camera
// mode does.
#pragma once

#include <vector>

#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "common/core/camera_geometry.h"
#include "common/field/field_model.h"

namespace legged::robot::testing {

class SyntheticCamera {
 public:
  SyntheticCamera(const RobotModel& model, double head_tilt_rad, double head_pan_rad);

  // Body-frame geometry (metres).
  void add_sphere(const Vec3& centre_m, double radius_m, ColourClass colour);
  void add_cylinder(const Vec2& axis_m, double radius_m, double z_min_m, double z_max_m, ColourClass colour);
  // A field beacon's two bands at `axis_m` (body frame).
  void add_beacon(const Vec2& axis_m, ColourClass top, ColourClass bottom, const FieldDef& def);

  BlobList render() const;

 private:
  struct Shape {
    bool sphere;
    Vec3 centre;  // sphere centre, or cylinder axis (x, y) with z unused
    double radius;
    double z_min, z_max;
    ColourClass colour;
  };
  double hit(const Shape& s, const Vec3& origin, const Vec3& dir) const;

  HeadCameraPose pose_;
  PinholeModel pinhole_;
  std::vector<Shape> shapes_;
};

}  // namespace legged::robot::testing
