// Scan conversion for the blob camera: a canvas of (object id, colour class)
// pixel keys, convex polygon and ellipse fills, and the field-to-image
// projection with near-plane clipping.
//
// REQUIRES: a CameraPose (field frame) and the PinholeModel of
//           common/core/camera_geometry.h.
// PROVIDES: Canvas::fill_* overwrite every pixel whose centre (i+0.5, j+0.5)
//           lies inside the shape (boundary inclusive), so later draws hide
//           earlier ones (painter's algorithm; the caller orders the draws).
//           Projector::draw_polygon clips a convex planar field-frame polygon
//           to camera z > kNearPlaneM before projecting; nothing behind the
//           camera is ever drawn. Work is bounded by each shape's bounding box.
#pragma once

#include <cstdint>
#include <vector>

#include "common/core/camera_geometry.h"
#include "common/core/colour_class.h"
#include "common/core/geometry.h"

namespace legged::worldsim {

struct CameraPose;

constexpr double kNearPlaneM = 0.01;
constexpr int kMaxPolygonVertices = 16;  // inputs up to 15 vertices (one clip adds at most one)

struct ImagePoint {
  double u = 0, v = 0;
};

// Each pixel holds one key = object * kColourClassCount + colour, so the
// blob pass reads a single byte per pixel and can work in runs.
inline uint8_t pixel_key(uint8_t object, ColourClass colour) {
  return static_cast<uint8_t>(object * kColourClassCount + static_cast<int>(colour));
}
inline uint8_t key_object(uint8_t key) { return static_cast<uint8_t>(key / kColourClassCount); }
inline ColourClass key_colour(uint8_t key) { return static_cast<ColourClass>(key % kColourClassCount); }

class Canvas {
 public:
  Canvas(int width_px, int height_px);

  int width() const { return width_; }
  int height() const { return height_; }
  // Convex polygon in continuous image coordinates, n >= 3.
  void fill_convex(const ImagePoint* pts, int n, ColourClass colour, uint8_t object);
  // Axis-aligned ellipse centred at (uc, vc) with radii ru, rv (pixels).
  void fill_ellipse(double uc, double vc, double ru, double rv, ColourClass colour, uint8_t object);

  // Row-major pixel keys (0: nothing drawn).
  const std::vector<uint8_t>& keys() const { return keys_; }
  std::vector<ColourClass> labels() const;

 private:
  void fill_span(int row, double x_left, double x_right, ColourClass colour, uint8_t object);

  int width_, height_;
  std::vector<uint8_t> keys_;
};

class Projector {
 public:
  Projector(const CameraPose& pose, const PinholeModel& pinhole);

  // Field-frame point to camera frame.
  Vec3 to_camera(const Vec3& field_m) const;
  // Clips a convex planar polygon (field frame, n <= kMaxPolygonVertices - 1)
  // at the near plane, projects it and fills it.
  void draw_polygon(const Vec3* field_pts, int n, ColourClass colour, uint8_t object, Canvas* canvas) const;
  // A sphere, drawn as the disc of radius f*r/z around its projected centre.
  void draw_sphere(const Vec3& centre_field_m, double radius_m, ColourClass colour, uint8_t object,
                   Canvas* canvas) const;
  const Vec3& camera_position_m() const { return position_m_; }

 private:
  Vec3 position_m_;
  Mat3 field_to_camera_;
  PinholeModel pinhole_;
};

}  // namespace legged::worldsim
