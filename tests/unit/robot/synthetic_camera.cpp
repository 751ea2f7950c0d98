#include "tests/unit/robot/synthetic_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace legged::robot::testing {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Smallest positive root of a t^2 + b t + c = 0 that satisfies `ok`.
template <typename Ok>
double smallest_root(double a, double b, double c, Ok ok) {
  if (std::abs(a) < 1e-15) return kNoHit;
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return kNoHit;
  const double sq = std::sqrt(disc);
  double roots[2] = {(-b - sq) / (2 * a), (-b + sq) / (2 * a)};
  if (roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  for (double t : roots) {
    if (t > 1e-9 && ok(t)) return t;
  }
  return kNoHit;
}

}  // namespace

SyntheticCamera::SyntheticCamera(const RobotModel& model, double head_tilt_rad, double head_pan_rad)
    : pose_(head_camera_pose(model.head, head_tilt_rad, head_pan_rad)), pinhole_(model.camera) {}

void SyntheticCamera::add_sphere(const Vec3& centre_m, double radius_m, ColourClass colour) {
  shapes_.push_back({true, centre_m, radius_m, 0, 0, colour});
}

void SyntheticCamera::add_cylinder(const Vec2& axis_m, double radius_m, double z_min_m, double z_max_m,
                                   ColourClass colour) {
  shapes_.push_back({false, {axis_m.x, axis_m.y, 0}, radius_m, z_min_m, z_max_m, colour});
}

void SyntheticCamera::add_beacon(const Vec2& axis_m, ColourClass top, ColourClass bottom, const FieldDef& def) {
  const double r = def.beacon_diameter_m / 2, z0 = def.beacon_base_m, band = def.beacon_band_m;
  add_cylinder(axis_m, r, z0, z0 + band, bottom);
  add_cylinder(axis_m, r, z0 + band, z0 + 2 * band, top);
}

double SyntheticCamera::hit(const Shape& s, const Vec3& o, const Vec3& d) const {
  if (s.sphere) {
    const Vec3 oc = o - s.centre;
    return smallest_root(d.dot(d), 2 * oc.dot(d), oc.dot(oc) - s.radius * s.radius, [](double) { return true; });
  }
  const double ox = o.x - s.centre.x, oy = o.y - s.centre.y;
  double best = smallest_root(d.x * d.x + d.y * d.y, 2 * (ox * d.x + oy * d.y), ox * ox + oy * oy - s.radius * s.radius,
                              [&](double t) {
                                const double z = o.z + t * d.z;
                                return z >= s.z_min && z <= s.z_max;
                              });
  for (double zc : {s.z_min, s.z_max}) {  // end caps
    if (std::abs(d.z) < 1e-12) continue;
    const double t = (zc - o.z) / d.z;
    if (t <= 1e-9 || t >= best) continue;
    const double x = ox + t * d.x, y = oy + t * d.y;
    if (x * x + y * y <= s.radius * s.radius) best = t;
  }
  return best;
}

BlobList SyntheticCamera::render() const {
  struct Acc {
    int x_min = 1 << 20, y_min = 1 << 20, x_max = -1, y_max = -1;
    uint32_t count = 0;
    double sx = 0, sy = 0;
  };
  std::vector<Acc> acc(shapes_.size());
  for (int j = 0; j < pinhole_.height_px; ++j) {
    for (int i = 0; i < pinhole_.width_px; ++i) {
      const Vec3 dir = pose_.camera_to_body * pinhole_.ray(i + 0.5, j + 0.5);
      double best = kNoHit;
      int which = -1;
      for (size_t k = 0; k < shapes_.size(); ++k) {
        const double t = hit(shapes_[k], pose_.position_m, dir);
        if (t < best) {
          best = t;
          which = static_cast<int>(k);
        }
      }
      if (which < 0) continue;
      Acc& a = acc[which];
      a.x_min = std::min(a.x_min, i);
      a.x_max = std::max(a.x_max, i);
      a.y_min = std::min(a.y_min, j);
      a.y_max = std::max(a.y_max, j);
      ++a.count;
      a.sx += i;
      a.sy += j;
    }
  }
  BlobList blobs;
  for (size_t k = 0; k < shapes_.size(); ++k) {
    const Acc& a = acc[k];
    if (a.count == 0) continue;
    Blob b;
    b.colour = shapes_[k].colour;
    b.x_min_px = a.x_min;
    b.y_min_px = a.y_min;
    b.x_max_px = a.x_max;
    b.y_max_px = a.y_max;
    b.pixel_count = a.count;
    // Mean of pixel centres, the convention of common/core/blob.h.
    b.centroid_x_px = a.sx / a.count + 0.5;
    b.centroid_y_px = a.sy / a.count + 0.5;
    blobs.push_back(b);
  }
  return blobs;
}

}  // namespace legged::robot::testing
