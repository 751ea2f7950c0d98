// The two image kinds of the onboard vision (seed chapter 3): the camera's
// interleaved YUV image and the label image colour classification makes of
// it.
//
// Both are non-owning views over row-major, tightly packed memory (no row
// padding); the caller owns the buffer and keeps it alive while the view is
// used. Image axes as in common/core/blob.h: x to the right, y down, (0,0)
// the top-left pixel.
#pragma once

#include <cstddef>
#include <cstdint>

#include "common/core/colour_class.h"

namespace legged::robot::vision {

// width*height pixels of three bytes each, Y then U then V.
struct YuvImageView {
  const uint8_t* data = nullptr;
  int width = 0;
  int height = 0;

  size_t pixel_count() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  size_t byte_count() const { return pixel_count() * 3; }
};

// width*height labels, one ColourClass byte per pixel. Every byte must be a
// valid ColourClass (below kColourClassCount); the classifier guarantees it.
struct LabelImageView {
  const ColourClass* data = nullptr;
  int width = 0;
  int height = 0;

  size_t pixel_count() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  ColourClass at(int x, int y) const { return data[static_cast<size_t>(y) * width + x]; }
};

}  // namespace legged::robot::vision
