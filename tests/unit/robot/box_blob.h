// Test helper: a Blob whose bounding box is given in pixels, with its
// centroid at the box centre (the pixel-index convention of
// common/core/blob.h) and `pixels` of it classified (full_box_blob: all).
#pragma once

#include <cstdint>

#include "common/core/blob.h"

namespace legged::robot::testing {

inline Blob box_blob(ColourClass c, int x0, int y0, int x1, int y1, uint32_t pixels) {
  return Blob{c, x0, y0, x1, y1, pixels, 0.5 * (x0 + x1 + 1), 0.5 * (y0 + y1 + 1)};
}

inline Blob full_box_blob(ColourClass c, int x0, int y0, int x1, int y1) {
  return box_blob(c, x0, y0, x1, y1, static_cast<uint32_t>((x1 - x0 + 1) * (y1 - y0 + 1)));
}

}  // namespace legged::robot::testing
