// The camera as object recognition uses it: image rays in the body frame
// for the head angles at which the image was taken, and the small solvers
// that turn apparent sizes into distances.
//
// REQUIRES: the robot model (camera and head geometry) and the head tilt,
//           pan and roll readings for the image (the camera-to-neck 3D
//           transform of seed 4.2 uses all three).
// PROVIDES: body-frame rays through image coordinates (continuous pixels,
//           the pixel (i, j) covering u in [i, i+1), v in [j, j+1), as in
//           common/core/camera_geometry.h), ray elevations, the neck-relative
//           measurement of a body-frame point, and the distance at which a
//           vertical segment of known heights subtends a measured angle.
#pragma once

#include "common/config/robot_model.h"
#include "common/core/camera_geometry.h"
#include "robot/perception/percepts.h"

namespace legged::robot {

class CameraView {
 public:
  CameraView(const RobotModel& model, double head_tilt_rad, double head_pan_rad, double head_roll_rad = 0.0);

  // Camera centre in the body frame.
  const Vec3& position_m() const { return pose_.position_m; }
  int width_px() const { return pinhole_.width_px; }
  int height_px() const { return pinhole_.height_px; }
  double fx() const { return pinhole_.fx; }
  double fy() const { return pinhole_.fy; }

  // Unit body-frame direction of the ray through image point (u, v).
  Vec3 ray(double u_px, double v_px) const;
  // Azimuth of that ray in the body frame (counter-clockwise from forward).
  double azimuth_rad(double u_px, double v_px) const;

  // Cosine of the angle between the ray through (u, v) and the optical axis.
  double camera_axis_cos(double u_px, double v_px) const;

  // Fills distance/bearing/elevation/position of `out` for a body-frame point.
  void measure_point(const Vec3& point_m, ObjectPercept* out) const;

  // The point on `dir` (unit, from the camera) whose horizontal distance from
  // the camera is `horizontal_m`.
  Vec3 point_at_horizontal(const Vec3& dir, double horizontal_m) const;

 private:
  HeadDef head_;
  HeadCameraPose pose_;
  PinholeModel pinhole_;
};

// Elevation of a body-frame direction above the horizontal plane.
double elevation_of(const Vec3& dir);
// Angle between two directions.
double angle_between(const Vec3& a, const Vec3& b);

// The horizontal distance from a viewpoint at height eye_z_m to a vertical
// segment [bottom_z_m, top_z_m] at which the segment spans top_elev_rad -
// bottom_elev_rad, measured. Searched on the branch where the span shrinks
// with distance (the far side of the span's maximum), within [0.01, 50] m.
double horizontal_distance_from_span(double eye_z_m, double bottom_z_m, double top_z_m,
                                     double span_rad);

}  // namespace legged::robot
