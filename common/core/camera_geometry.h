// The robot camera's geometry, shared by the world (which renders what the
// camera sees) and the robot (which measures objects in its image), so both
// sides agree on one model.
//
// Frames:
//  - body frame: origin on the ground below the body centre, +x forward,
//    +y left, +z up (metres);
//  - camera frame: +x right in the image, +y down, +z along the optical axis.
// Head: the neck joint sits at (neck_forward_m, 0, neck_height_m) in the
// body frame. The head turns by pan about +z (positive = left), then by
// tilt about its own lateral axis (positive = up); the camera sits
// snout_length_m along the head's forward axis from the neck joint and looks
// along it. Last, roll turns the head about that forward axis (positive =
// right-handed about forward: the head's left side goes up);
// it moves no point of the camera, only its orientation.
// Pinhole: f_x = (W/2)/tan(hfov/2), f_y = (H/2)/tan(vfov/2); a camera-frame
// point (X, Y, Z>0) lands at u = W/2 + f_x X/Z, v = H/2 + f_y Y/Z, and the
// pixel (i, j) covers u in [i, i+1), v in [j, j+1).
#pragma once

#include <array>
#include <cmath>

#include "common/config/robot_model.h"
#include "common/core/geometry.h"

namespace legged {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  double norm() const { return std::sqrt(x * x + y * y + z * z); }
};

// Row-major 3x3 rotation.
struct Mat3 {
  std::array<double, 9> m{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  Vec3 operator*(const Vec3& v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
  Mat3 transposed() const { return {{m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}}; }
};

// Camera position and orientation in the body frame for given head angles.
struct HeadCameraPose {
  Vec3 position_m;        // camera centre, body frame
  Mat3 camera_to_body;    // columns: camera x, y, z axes in body coordinates
};

inline HeadCameraPose head_camera_pose(const HeadDef& head, double tilt_rad, double pan_rad,
                                       double roll_rad = 0.0) {
  const double cp = std::cos(pan_rad), sp = std::sin(pan_rad);
  const double ct = std::cos(tilt_rad), st = std::sin(tilt_rad);
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  // Head forward, left and up axes in the body frame (before roll).
  const Vec3 fwd{cp * ct, sp * ct, st};
  const Vec3 left0{-sp, cp, 0.0};
  const Vec3 up0{-cp * st, -sp * st, ct};
  // Roll about fwd: left turns toward up.
  const Vec3 left = left0 * cr + up0 * sr;
  const Vec3 up = up0 * cr - left0 * sr;
  HeadCameraPose p;
  p.position_m = Vec3{head.neck_forward_m, 0.0, head.neck_height_m} + fwd * head.snout_length_m;
  // camera x = right = -left, camera y = down = -up, camera z = forward.
  p.camera_to_body.m = {-left.x, -up.x, fwd.x, -left.y, -up.y, fwd.y, -left.z, -up.z, fwd.z};
  return p;
}

struct PinholeModel {
  int width_px = 88;
  int height_px = 60;
  double fx = 0, fy = 0;

  explicit PinholeModel(const CameraDef& cam)
      : width_px(cam.width_px),
        height_px(cam.height_px),
        fx((cam.width_px / 2.0) / std::tan(cam.hfov_rad / 2.0)),
        fy((cam.height_px / 2.0) / std::tan(cam.vfov_rad / 2.0)) {}

  // Image coordinates (continuous) of a camera-frame point with z > 0.
  double u(const Vec3& c) const { return width_px / 2.0 + fx * c.x / c.z; }
  double v(const Vec3& c) const { return height_px / 2.0 + fy * c.y / c.z; }
  // The camera-frame ray (z = 1) through continuous image coordinates.
  Vec3 ray(double u_px, double v_px) const {
    return {(u_px - width_px / 2.0) / fx, (v_px - height_px / 2.0) / fy, 1.0};
  }
};

}  // namespace legged
