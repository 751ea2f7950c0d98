// Colour classification of a whole camera image (seed section 3.2).
//
// REQUIRES: a ColourTable and a YUV image (robot/vision/image.h).
// PROVIDES: the label image: for every pixel, in the same row-major order,
//           table.classify(Y, U, V). Pixels no colour was trained for are
//           ColourClass::kUnclassified.
//
// One pass over the image; per pixel two table look-ups and no branch.
#pragma once

#include <vector>

#include "common/core/colour_class.h"
#include "robot/vision/colour_table.h"
#include "robot/vision/image.h"

namespace legged::robot::vision {

// Writes image.pixel_count() labels to `labels` (caller-owned, at least that
// many; it must not overlap the image).
void classify_image(const ColourTable& table, const YuvImageView& image, ColourClass* labels);

// Convenience: resizes `labels` to the image (no allocation once its
// capacity suffices) and classifies into it.
void classify_image(const ColourTable& table, const YuvImageView& image, std::vector<ColourClass>* labels);

}  // namespace legged::robot::vision
