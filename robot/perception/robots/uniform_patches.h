// The image feature the seed's Robot Recognition Algorithm measures (report
// section 4.3.2): a team's uniform patches in one image, noise discarded,
// and their average size.
//
// REQUIRES: the blobs of one image (common/core/blob.h) and a uniform colour
//           (robot_red or robot_blue).
// PROVIDES: group_uniform_patches(): all blobs of that colour are one robot
//           (the seed reports at most one robot per team a frame):
//   - noise floor = largest patch / noise_floor_divisor (the seed's
//     "Largest Patch / N"), never below min_patch_pixels; smaller blobs are
//     dropped;
//   - a kept patch of at least large_patch_ratio times the smallest kept
//     patch counts as round(pixels / smallest) patches (the seed's "large
//     patch treated as if it was multiple patches": touching uniform
//     patches merge into one blob);
//   - avg_pixels = kept pixels / counted patches, the input of the distance
//     curve; bounding box and pixel-weighted centroid of the kept patches.
// Pure. Kept separate from recognition so that the tool fitting the
// distance curve (tools/robot_distance_fit) measures exactly this feature.
#pragma once

#include <cstdint>
#include <vector>

#include "common/core/blob.h"

namespace legged::robot {

struct UniformPatchParams {
  double noise_floor_divisor = 8.0;  // the seed's N
  uint32_t min_patch_pixels = 3;
  double large_patch_ratio = 3.0;
};

struct UniformPatches {
  ColourClass colour = ColourClass::kUnclassified;
  std::vector<int> blob_indices;  // the kept patches, largest first
  uint64_t total_pixels = 0;
  double counted_patches = 0.0;
  double avg_pixels = 0.0;
  int x_min_px = 0, y_min_px = 0, x_max_px = -1, y_max_px = -1;
  double centroid_x_px = 0.0, centroid_y_px = 0.0;

  bool empty() const { return blob_indices.empty(); }
  int width_px() const { return x_max_px - x_min_px + 1; }
  int height_px() const { return y_max_px - y_min_px + 1; }
};

UniformPatches group_uniform_patches(const BlobList& blobs, ColourClass colour,
                                     const UniformPatchParams& params = UniformPatchParams());

}  // namespace legged::robot
