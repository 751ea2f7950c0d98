// FrameVision: one camera image to its blobs, the onboard vision of image
// camera mode (seed chapter 3 and 4.1): classify every pixel with the
// colour table, then form the four-connected blobs of all colours at once.
//
// REQUIRES: a ColourTable (shared, read only) and YUV images (image.h).
// PROVIDES: process(image) -> the BlobList of the image (blob_former.h's
//           order and conventions), blobs smaller than min_blob_pixels
//           dropped (isolated noise pixels that a table cell got wrong);
//           labels() -> the classified image of the last call (for --dump
//           and diagnostics).
//
// Owns its buffers and reuses them: after the first image of a size, a
// call allocates nothing. Not thread-safe: one per robot brain.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/core/blob.h"
#include "robot/vision/blob_former.h"
#include "robot/vision/colour_table.h"
#include "robot/vision/image.h"

namespace legged::robot::vision {

class FrameVision {
 public:
  static constexpr uint32_t kDefaultMinBlobPixels = 2;

  explicit FrameVision(std::shared_ptr<const ColourTable> table, uint32_t min_blob_pixels = kDefaultMinBlobPixels);

  const BlobList& process(const YuvImageView& image);

  // The label image of the last process() call (width x height of that image).
  LabelImageView labels() const { return {labels_.data(), width_, height_}; }
  const ColourTable& table() const { return *table_; }

 private:
  std::shared_ptr<const ColourTable> table_;
  uint32_t min_blob_pixels_;
  std::vector<ColourClass> labels_;
  int width_ = 0;
  int height_ = 0;
  BlobFormer former_;
};

}  // namespace legged::robot::vision
