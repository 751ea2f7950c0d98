// A minimal PNG writer for 8-bit RGB images (zlib for the compression).
//
// REQUIRES: width x height pixels, 3 bytes each (R, G, B), row-major.
// PROVIDES: write_png_rgb(path, ...): a valid PNG file (IHDR, one IDAT,
//           IEND; colour type 2, bit depth 8, no interlace), written to a
//           temporary beside `path` and renamed, so a reader never sees half
//           a file; encode_png_rgb(): the same bytes in memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/status.h"

namespace legged::robot::figure {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3

  RgbImage() = default;
  RgbImage(int w, int h, uint8_t fill = 0) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, fill) {}
  void set(int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    uint8_t* p = &rgb[(static_cast<size_t>(y) * width + x) * 3];
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }
};

Expected<std::vector<uint8_t>> encode_png_rgb(const RgbImage& image);
Status write_png_rgb(const std::string& path, const RgbImage& image);

}  // namespace legged::robot::figure
