// The image camera mode: the YUV image a robot's camera would see.
//
// REQUIRES: the field, the robot model (field of view, head geometry), an
//           ImageCameraDef (resolution, lighting, noise, exposure), and per
//           image a Scene, the viewer, the match seed, the tick and the
//           camera's angular speed.
// PROVIDES: an interleaved YUV frame (Y, U, V bytes per pixel, row-major,
//           the layout of robot/vision/image.h's YuvImageView), optionally
//           with its ground truth: the per-pixel colour class (the blob
//           camera's label buffer: kUnclassified for robot bodies and the
//           background) and the objects in view.
//
// How a frame is made (docs/vision.md has the palette and the figures):
//  1. The blob camera draws the scene far to near into a canvas of
//     (object id, colour class) per pixel, at this camera's resolution.
//  2. Each pixel gets its surface's base colour (image_palette.h); robot
//     bodies are dark; where nothing was drawn (beyond and above the walls)
//     the hall is painted: blocks of clutter by azimuth and elevation of the
//     pixel's ray, among them skin tones and orange-ish distractors. The
//     hall is fixed by hall_seed, so it stays put as the camera turns.
//  3. The ball is shaded: darker toward its rim and its bottom.
//  4. The light's colour: with light_warmth w != 0 each colour's RGB
//     (BT.601 full range, from its YUV) has R scaled by 1 + w and B by
//     1 - w, G kept: w > 0 a warmer (yellower) light than the training
//     light, w < 0 a whiter (bluer) one; w = 0 leaves every colour as it is.
//     Then lighting scales Y by `lighting` and chroma (U-128, V-128) by
//     1 - chroma_compression * (1 - lighting).
//  5. Motion blur: a horizontal box of |angular speed| * exposure_s * f_x
//     pixels (f_x the pinhole's focal length in pixels), so colours of
//     neighbouring surfaces mix (red beside yellow gives orange, seed 4.2.3).
//  6. Sensor noise: independent Gaussian noise of noise_sigma on Y, U and V,
//     drawn from an RngStream seeded by (seed, viewer, tick); then rounding
//     and clamping to 0..255.
// Truth labels are the unblurred, noise-free labels of step 1.
//
// Deterministic: the same inputs give the same bytes. render() is const and
// safe to call from several threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/image_palette.h"

namespace legged::worldsim {

struct ImageCameraDef {
  int width_px = 88;  // 88x60 (the seed's medium resolution), 176x120, 44x30
  int height_px = 60;
  double lighting = 1.0;            // 1.0 = the training light; scales Y
  double chroma_compression = 0.5;  // chroma scale = 1 - this * (1 - lighting)
  double noise_sigma = 2.0;         // per channel, in Y/U/V units
  double exposure_s = 1.0 / 30.0;   // motion blur: px = |w| * exposure_s * f_x
  double max_blur_px = 24.0;
  bool ball_shading = true;
  uint64_t hall_seed = 2000;  // the background hall's layout
  double light_warmth = 0.0;  // the light's colour against the training light (step 4), in [-0.5, 0.5]
};

// One visible (object, colour) part, from the canvas before blur and noise.
struct VisibleObject {
  uint8_t object = 0;  // worldsim::object_id
  ColourClass colour = ColourClass::kUnclassified;
  int pixel_count = 0;
  int x_min_px = 0, y_min_px = 0, x_max_px = 0, y_max_px = 0;
};

// "carpet", "border", "yellow_goal", "blue_goal", "beacon_0".."beacon_5",
// "ball", "robot_0".."robot_5" (wire ids), "none".
std::string object_name(uint8_t object);

struct YuvFrame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> yuv;  // width * height * 3 bytes: Y, U, V per pixel
};

class ImageCamera {
 public:
  // field must outlive the camera; the robot model is copied (its camera
  // resolution replaced by def's).
  ImageCamera(const FieldModel& field, const RobotModel& model, const ImageCameraDef& def = ImageCameraDef());
  ImageCamera(const ImageCamera&) = delete;
  ImageCamera& operator=(const ImageCamera&) = delete;

  const ImageCameraDef& def() const { return def_; }
  // Blur length in pixels per rad/s of camera angular speed.
  double blur_px_per_radps() const { return def_.exposure_s * pinhole_.fx; }

  // The frame robot `viewer_wire_id` sees. `truth` and `objects` may be null.
  YuvFrame render(const Scene& scene, int viewer_wire_id, uint64_t seed, int64_t tick, double angular_speed_radps,
                  LabelImage* truth = nullptr, std::vector<VisibleObject>* objects = nullptr) const;

 private:
  static constexpr int kHallAzimuthBins = 120;  // 3 degrees each
  static constexpr int kHallElevationBins = 16;  // 6 degrees each, from -30 degrees up
  static constexpr int kNoiseTableSize = 4096;
  // The hall's azimuth and elevation are sampled every kHallStep columns of
  // a row and interpolated between: exact enough for blocks of 3 x 6
  // degrees, and a quarter of the trigonometry.
  static constexpr int kHallStep = 4;

  Yuv lit(Yuv c) const;
  // The hall's block of an (unwrapped) azimuth, 0..kHallAzimuthBins-1, and
  // of an elevation, 0..kHallElevationBins-1 (radians); hall_ is indexed by
  // azimuth block * kHallElevationBins + elevation block. elevation_block()
  // is elevation_bin() by the thresholds.
  static int azimuth_block(double azimuth_rad);
  int elevation_block(double elevation_rad) const;
  static int elevation_bin(double elevation_rad);

  const FieldModel& field_;
  RobotModel model_;
  ImageCameraDef def_;
  PinholeModel pinhole_;
  BlobCamera blobs_;
  std::array<Yuv, object_id::kCount * kColourClassCount> key_colour_{};  // lit, per canvas key
  // Lit hall colours as Y, U, V and an unused fourth float.
  std::array<std::array<float, 4>, kHallAzimuthBins * kHallElevationBins> hall_{};
  // The smallest elevation (radians) of each elevation block ([0]: -inf).
  std::array<double, kHallElevationBins> elevation_threshold_{};
  std::array<float, kNoiseTableSize> noise_{};  // noise_sigma * a unit normal deviate, Y/U/V units
  // Per hall sample q: the camera ray's x at z = 1 through column
  // q * kHallStep + 0.5 (pixels; the row's last sample is past the edge).
  std::vector<double> hall_ray_x_;
};

}  // namespace legged::worldsim
