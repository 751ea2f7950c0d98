#include "robot/perception/robots/uniform_patches.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {

UniformPatches group_uniform_patches(const BlobList& blobs, ColourClass colour, const UniformPatchParams& params) {
  UniformPatches out;
  out.colour = colour;
  uint32_t largest = 0;
  for (const Blob& b : blobs) {
    if (b.colour == colour) largest = std::max(largest, b.pixel_count);
  }
  const double floor_px =
      std::max(static_cast<double>(params.min_patch_pixels), largest / std::max(1.0, params.noise_floor_divisor));
  for (int i = 0; i < static_cast<int>(blobs.size()); ++i) {
    if (blobs[i].colour == colour && blobs[i].pixel_count >= floor_px) out.blob_indices.push_back(i);
  }
  if (out.blob_indices.empty()) return out;
  std::stable_sort(out.blob_indices.begin(), out.blob_indices.end(),
                   [&](int a, int b) { return blobs[a].pixel_count > blobs[b].pixel_count; });

  const double smallest = blobs[out.blob_indices.back()].pixel_count;
  out.x_min_px = blobs[out.blob_indices.front()].x_min_px;
  out.y_min_px = blobs[out.blob_indices.front()].y_min_px;
  double sum_x = 0.0, sum_y = 0.0;
  for (int i : out.blob_indices) {
    const Blob& b = blobs[i];
    out.total_pixels += b.pixel_count;
    const double ratio = b.pixel_count / smallest;
    out.counted_patches += ratio >= params.large_patch_ratio ? std::round(ratio) : 1.0;
    out.x_min_px = std::min(out.x_min_px, b.x_min_px);
    out.y_min_px = std::min(out.y_min_px, b.y_min_px);
    out.x_max_px = std::max(out.x_max_px, b.x_max_px);
    out.y_max_px = std::max(out.y_max_px, b.y_max_px);
    sum_x += b.centroid_x_px * b.pixel_count;
    sum_y += b.centroid_y_px * b.pixel_count;
  }
  out.avg_pixels = out.total_pixels / out.counted_patches;
  out.centroid_x_px = sum_x / out.total_pixels;
  out.centroid_y_px = sum_y / out.total_pixels;
  return out;
}

}  // namespace legged::robot
