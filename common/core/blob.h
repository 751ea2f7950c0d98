// A colour blob in image pixels: the unit the world's fast camera mode
// synthesises and the robot's vision forms from a classified image.
// Image axes: x to the right, y down, (0,0) the top-left pixel; bounds are
// inclusive pixel indices. The centroid is in continuous image coordinates:
// the mean of the pixel centres (i + 0.5, j + 0.5), the convention of
// common/core/camera_geometry.h, so a one-pixel blob at column 3 has
// centroid_x_px 3.5. The world's blob camera and the robot's blob former
// both produce it that way.
#pragma once

#include <cstdint>
#include <vector>

#include "common/core/colour_class.h"

namespace legged {

struct Blob {
  ColourClass colour = ColourClass::kUnclassified;
  int x_min_px = 0;
  int y_min_px = 0;
  int x_max_px = 0;
  int y_max_px = 0;
  uint32_t pixel_count = 0;
  double centroid_x_px = 0.0;
  double centroid_y_px = 0.0;

  int width_px() const { return x_max_px - x_min_px + 1; }
  int height_px() const { return y_max_px - y_min_px + 1; }
};

using BlobList = std::vector<Blob>;

}  // namespace legged
