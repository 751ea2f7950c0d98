#include "worldsim/camera/rasteriser.h"

#include <algorithm>
#include <cmath>

#include "worldsim/camera/blob_camera.h"

namespace legged::worldsim {

Canvas::Canvas(int width_px, int height_px)
    : width_(width_px), height_(height_px), keys_(static_cast<size_t>(width_px) * height_px, 0) {}

std::vector<ColourClass> Canvas::labels() const {
  std::vector<ColourClass> out(keys_.size());
  for (size_t k = 0; k < keys_.size(); ++k) out[k] = key_colour(keys_[k]);
  return out;
}

void Canvas::fill_span(int row, double x_left, double x_right, ColourClass colour, uint8_t object) {
  // Clamp before converting so far-off coordinates never overflow an int.
  x_left = std::max(x_left, -1.0);
  x_right = std::min(x_right, width_ + 1.0);
  const int i0 = std::max(0, static_cast<int>(std::ceil(x_left - 0.5)));
  const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(x_right - 0.5)));
  if (i0 > i1) return;
  const size_t base = static_cast<size_t>(row) * width_;
  std::fill(keys_.begin() + base + i0, keys_.begin() + base + i1 + 1, pixel_key(object, colour));
}

void Canvas::fill_convex(const ImagePoint* pts, int n, ColourClass colour, uint8_t object) {
  double v_min = pts[0].v, v_max = pts[0].v, u_min = pts[0].u, u_max = pts[0].u;
  for (int k = 1; k < n; ++k) {
    v_min = std::min(v_min, pts[k].v);
    v_max = std::max(v_max, pts[k].v);
    u_min = std::min(u_min, pts[k].u);
    u_max = std::max(u_max, pts[k].u);
  }
  if (u_max < 0.0 || u_min > width_ || v_max < 0.0 || v_min > height_) return;
  const int j0 = std::max(0, static_cast<int>(std::ceil(std::max(v_min, -1.0) - 0.5)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(std::min(v_max, height_ + 1.0) - 0.5)));
  // Per edge a -> b: its v range and the differences of the crossing formula.
  struct Edge {
    double v_lo, v_hi, au, av, bu, du, dv;
    bool flat;  // a.v == b.v
  };
  Edge edges[kMaxPolygonVertices];
  for (int k = 0; k < n; ++k) {
    const ImagePoint& a = pts[k];
    const ImagePoint& b = pts[k + 1 < n ? k + 1 : 0];
    edges[k] = {std::min(a.v, b.v), std::max(a.v, b.v), a.u, a.v, b.u, b.u - a.u, b.v - a.v, a.v == b.v};
  }
  for (int j = j0; j <= j1; ++j) {
    const double vc = j + 0.5;
    double xl = 1e300, xr = -1e300;
    for (int k = 0; k < n; ++k) {
      const Edge& e = edges[k];
      if (e.v_hi < vc || e.v_lo > vc) continue;
      if (e.flat) {
        xl = std::min(xl, std::min(e.au, e.bu));
        xr = std::max(xr, std::max(e.au, e.bu));
      } else {
        const double x = e.au + (vc - e.av) / e.dv * e.du;
        xl = std::min(xl, x);
        xr = std::max(xr, x);
      }
    }
    if (xl <= xr) fill_span(j, xl, xr, colour, object);
  }
}

void Canvas::fill_ellipse(double uc, double vc, double ru, double rv, ColourClass colour, uint8_t object) {
  if (ru <= 0.0 || rv <= 0.0) return;
  if (uc + ru < 0.0 || uc - ru > width_ || vc + rv < 0.0 || vc - rv > height_) return;
  const int j0 = std::max(0, static_cast<int>(std::ceil(std::max(vc - rv, -1.0) - 0.5)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(std::min(vc + rv, height_ + 1.0) - 0.5)));
  for (int j = j0; j <= j1; ++j) {
    const double dy = (j + 0.5 - vc) / rv;
    const double q = 1.0 - dy * dy;
    if (q < 0.0) continue;
    const double half = ru * std::sqrt(q);
    fill_span(j, uc - half, uc + half, colour, object);
  }
}

Projector::Projector(const CameraPose& pose, const PinholeModel& pinhole)
    : position_m_(pose.position_m), field_to_camera_(pose.camera_to_field.transposed()), pinhole_(pinhole) {}

Vec3 Projector::to_camera(const Vec3& field_m) const { return field_to_camera_ * (field_m - position_m_); }

namespace {

// N values of T left uninitialised (T's member initialisers would zero
// them on every call): the polygon's vertex buffers.
template <typename T, int N>
struct Scratch {
  Scratch() {}
  T& operator[](int i) { return a[i]; }
  union {
    T a[N];
  };
};

}  // namespace

void Projector::draw_polygon(const Vec3* field_pts, int n, ColourClass colour, uint8_t object, Canvas* canvas) const {
  Scratch<Vec3, kMaxPolygonVertices> cam;
  bool any_in_front = false;
  for (int k = 0; k < n; ++k) {
    cam[k] = to_camera(field_pts[k]);
    any_in_front |= cam[k].z > kNearPlaneM;
  }
  if (!any_in_front) return;
  // Sutherland-Hodgman against the single plane z = kNearPlaneM.
  Scratch<Vec3, kMaxPolygonVertices> clipped;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& a = cam[k];
    const Vec3& b = cam[k + 1 < n ? k + 1 : 0];
    const bool a_in = a.z > kNearPlaneM, b_in = b.z > kNearPlaneM;
    if (a_in) clipped[m++] = a;
    if (a_in != b_in && m < kMaxPolygonVertices) {
      const double t = (kNearPlaneM - a.z) / (b.z - a.z);
      clipped[m++] = a + (b - a) * t;
    }
    if (m >= kMaxPolygonVertices) break;
  }
  if (m < 3) return;
  Scratch<ImagePoint, kMaxPolygonVertices> img;
  for (int k = 0; k < m; ++k) {
    // Points on the plane itself are nudged so the division stays finite.
    Vec3 c = clipped[k];
    if (c.z < kNearPlaneM) c.z = kNearPlaneM;
    img[k] = {pinhole_.u(c), pinhole_.v(c)};
  }
  canvas->fill_convex(img.a, m, colour, object);
}

void Projector::draw_sphere(const Vec3& centre_field_m, double radius_m, ColourClass colour, uint8_t object,
                            Canvas* canvas) const {
  const Vec3 c = to_camera(centre_field_m);
  if (c.z <= kNearPlaneM) return;
  canvas->fill_ellipse(pinhole_.u(c), pinhole_.v(c), pinhole_.fx * radius_m / c.z, pinhole_.fy * radius_m / c.z, colour,
                       object);
}

}  // namespace legged::worldsim
