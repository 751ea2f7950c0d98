#include "robot/perception/camera_view.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {

CameraView::CameraView(const RobotModel& model, double head_tilt_rad, double head_pan_rad, double head_roll_rad)
    : head_(model.head),
      pose_(head_camera_pose(model.head, head_tilt_rad, head_pan_rad, head_roll_rad)),
      pinhole_(model.camera) {}

Vec3 CameraView::ray(double u_px, double v_px) const {
  const Vec3 d = pose_.camera_to_body * pinhole_.ray(u_px, v_px);
  return d * (1.0 / d.norm());
}

double CameraView::azimuth_rad(double u_px, double v_px) const {
  const Vec3 d = ray(u_px, v_px);
  return std::atan2(d.y, d.x);
}

double CameraView::camera_axis_cos(double u_px, double v_px) const {
  const Vec3 c = pinhole_.ray(u_px, v_px);
  return 1.0 / c.norm();
}

void CameraView::measure_point(const Vec3& point_m, ObjectPercept* out) const {
  const Vec3 rel = point_m - Vec3{head_.neck_forward_m, 0.0, head_.neck_height_m};
  const double ground_m = std::hypot(rel.x, rel.y);
  out->distance_m = ground_m;
  out->bearing_rad = std::atan2(rel.y, rel.x);
  out->elevation_rad = std::atan2(rel.z, ground_m);
  out->position_m = {point_m.x, point_m.y};
}

Vec3 CameraView::point_at_horizontal(const Vec3& dir, double horizontal_m) const {
  const double h = std::max(std::hypot(dir.x, dir.y), 1e-9);
  return pose_.position_m + dir * (horizontal_m / h);
}

double elevation_of(const Vec3& dir) { return std::atan2(dir.z, std::hypot(dir.x, dir.y)); }

double angle_between(const Vec3& a, const Vec3& b) {
  const double c = a.dot(b) / std::max(a.norm() * b.norm(), 1e-12);
  return std::acos(std::clamp(c, -1.0, 1.0));
}

double horizontal_distance_from_span(double eye_z_m, double bottom_z_m, double top_z_m,
                                     double span_rad) {
  const double a = top_z_m - eye_z_m, b = bottom_z_m - eye_z_m;
  auto span_at = [&](double s) { return std::atan2(a, s) - std::atan2(b, s); };
  // When the eye is above or below the whole segment, the span peaks at
  // sqrt(a*b) and is ambiguous closer than that; objects are farther.
  double lo = 0.01, hi = 50.0;
  if (a * b > 0.0) lo = std::max(lo, std::sqrt(a * b));
  if (span_rad >= span_at(lo)) return lo;
  if (span_rad <= span_at(hi)) return hi;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (span_at(mid) > span_rad) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace legged::robot
