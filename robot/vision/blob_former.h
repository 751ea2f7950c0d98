// BlobFormer: four-connected colour blobs of a label image (seed section
// 4.1), for all colours in one pass.
//
// REQUIRES: a label image (robot/vision/image.h), every byte a valid
//           ColourClass; a minimum pixel count (default 1: every blob).
// PROVIDES: the BlobList (common/core/blob.h) of the image: one Blob per
//           maximal 4-connected set of same-colour pixels with at least the
//           minimum pixel count. Unclassified pixels form no blobs. Per blob:
//             colour, pixel_count,
//             x_min_px..x_max_px, y_min_px..y_max_px  inclusive bounds,
//             centroid_x_px, centroid_y_px  the mean of the pixel centres
//               (x + 0.5, y + 0.5), i.e. continuous image coordinates, as
//               worldsim's BlobCamera produces them.
//           Order: by colour (ascending ColourClass value), then by the
//           blob's first pixel in raster order (top row first, then left).
//
// Method. In the spirit of CMVision and the seed's run queue (Program 1):
// each row is cut into runs of one colour (eight pixels compared at a time
// inside long runs); each run is joined, by union-find over run indices,
// to the same-colour runs of the row above that overlap it in x. Unions
// always make the lower index the root, so a set's root is its first run
// and one forward pass turns every parent into a compact blob id. Then the
// runs' statistics are summed per blob (x sums are kept doubled and exact,
// in integers) and the blobs are placed by a counting sort on colour.
//
// Cost: O(pixels / 8 + runs) time. Memory: buffers owned by the former and
// reused: after a warm-up call with an image at least as complex (runs and
// blobs), a call allocates nothing. reserve() pre-sizes for the worst case
// (every pixel its own run and blob) if that guarantee is needed up front.
//
// Not thread-safe: use one BlobFormer per thread.
#pragma once

#include <cstdint>
#include <vector>

#include "common/core/blob.h"
#include "common/core/colour_class.h"
#include "robot/vision/image.h"

namespace legged::robot::vision {

class BlobFormer {
 public:
  BlobFormer() = default;

  // Pre-sizes every buffer for a width x height image of any content.
  void reserve(int width, int height);

  // The blobs of `labels` (see the header comment). An empty image (width or
  // height <= 0) has none. The list is owned by the former and stays valid
  // until the next call to form().
  const BlobList& form(const LabelImageView& labels, uint32_t min_pixel_count = 1);

  // Runs found by the last form() call (for benchmarks and diagnostics).
  size_t last_run_count() const { return runs_.size(); }

 private:
  struct Run {
    int32_t x0;  // inclusive
    int32_t x1;  // inclusive
    uint8_t colour;
  };
  struct Acc {
    uint64_t sum_2x;  // sum over pixels of 2*x
    uint64_t sum_y;
    uint32_t count;
    int32_t x_min, x_max, y_min, y_max;
    uint8_t colour;
  };

  void cut_row(const uint8_t* row, int width);
  void join_rows(int32_t prev_begin, int32_t prev_end, int32_t cur_begin, int32_t cur_end);
  int32_t find(int32_t i);
  void unite(int32_t a, int32_t b);

  std::vector<Run> runs_;
  std::vector<int32_t> parent_;     // union-find over runs; later blob ids
  std::vector<int32_t> row_start_;  // first run of each row, plus the end
  std::vector<Acc> acc_;
  BlobList blobs_;
};

}  // namespace legged::robot::vision
