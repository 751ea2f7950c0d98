#include "robot/vision/frame_vision.h"

#include <utility>

#include "robot/vision/classifier.h"

namespace legged::robot::vision {

FrameVision::FrameVision(std::shared_ptr<const ColourTable> table, uint32_t min_blob_pixels)
    : table_(std::move(table)), min_blob_pixels_(min_blob_pixels) {}

const BlobList& FrameVision::process(const YuvImageView& image) {
  classify_image(*table_, image, &labels_);
  width_ = image.width;
  height_ = image.height;
  return former_.form(labels(), min_blob_pixels_);
}

}  // namespace legged::robot::vision
