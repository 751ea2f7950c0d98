// Test support for the vision tests: seeded random label images and a
// plain flood-fill reference for blob formation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/blob.h"
#include "common/core/colour_class.h"
#include "common/core/rng.h"
#include "robot/vision/image.h"

namespace legged::robot::vision::testing {

struct LabelImage {
  int width = 0;
  int height = 0;
  std::vector<ColourClass> labels;

  LabelImageView view() const { return {labels.data(), width, height}; }
  ColourClass& at(int x, int y) { return labels[static_cast<size_t>(y) * width + x]; }
};

// The kinds of random content the property tests cover.
enum class Texture {
  kNoise,       // every pixel independent, all classes incl. unclassified
  kTwoColours,  // two classes at random, near the percolation threshold
  kSparse,      // mostly unclassified, a few scattered pixels
  kRegions,     // a background, large rectangles and ellipses, light noise
  kCombs,       // vertical teeth joined at the bottom: late merges
};
constexpr int kTextureCount = 5;
std::string texture_name(Texture t);

// A width x height image of texture `t`, drawn from `rng`.
LabelImage random_label_image(int width, int height, Texture t, RngStream& rng);

// Reference blobs by iterative flood fill (explicit stack, 4-connected),
// in the order BlobFormer documents: by colour, then by first pixel in
// raster order. Centroids are means of (x + 0.5, y + 0.5).
BlobList flood_fill_blobs(const LabelImageView& image, uint32_t min_pixel_count = 1);

// "orange 12px [3..7]x[0..2] c=(5.1,1.2)", for failure messages.
std::string describe(const Blob& b);

}  // namespace legged::robot::vision::testing
