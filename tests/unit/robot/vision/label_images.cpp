#include "tests/unit/robot/vision/label_images.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace legged::robot::vision::testing {
namespace {

ColourClass random_class(RngStream& rng, bool allow_unclassified) {
  const uint64_t lo = allow_unclassified ? 0 : 1;
  return static_cast<ColourClass>(lo + rng.below(kColourClassCount - lo));
}

int random_in(RngStream& rng, int lo, int hi) {  // inclusive
  return lo + static_cast<int>(rng.below(static_cast<uint64_t>(hi - lo + 1)));
}

}  // namespace

std::string texture_name(Texture t) {
  switch (t) {
    case Texture::kNoise:
      return "noise";
    case Texture::kTwoColours:
      return "two_colours";
    case Texture::kSparse:
      return "sparse";
    case Texture::kRegions:
      return "regions";
    case Texture::kCombs:
      return "combs";
  }
  return "?";
}

LabelImage random_label_image(int width, int height, Texture t, RngStream& rng) {
  LabelImage img;
  img.width = width;
  img.height = height;
  img.labels.assign(static_cast<size_t>(width) * height, ColourClass::kUnclassified);
  switch (t) {
    case Texture::kNoise:
      for (auto& l : img.labels) l = random_class(rng, true);
      break;
    case Texture::kTwoColours: {
      const ColourClass a = random_class(rng, false), b = random_class(rng, true);
      const double p = rng.uniform(0.4, 0.6);
      for (auto& l : img.labels) l = rng.bernoulli(p) ? a : b;
      break;
    }
    case Texture::kSparse: {
      const double p = rng.uniform(0.01, 0.1);
      for (auto& l : img.labels) {
        if (rng.bernoulli(p)) l = random_class(rng, false);
      }
      break;
    }
    case Texture::kRegions: {
      std::fill(img.labels.begin(), img.labels.end(), random_class(rng, true));
      const int shapes = random_in(rng, 1, 8);
      for (int s = 0; s < shapes; ++s) {
        const ColourClass c = random_class(rng, true);
        const int x0 = random_in(rng, 0, width - 1), y0 = random_in(rng, 0, height - 1);
        const int x1 = random_in(rng, x0, width - 1), y1 = random_in(rng, y0, height - 1);
        const bool ellipse = rng.bernoulli(0.5);
        const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        const double rx = 0.5 * (x1 - x0) + 0.5, ry = 0.5 * (y1 - y0) + 0.5;
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            const double dx = (x - cx) / rx, dy = (y - cy) / ry;
            if (!ellipse || dx * dx + dy * dy <= 1.0) img.at(x, y) = c;
          }
        }
      }
      const double noise = rng.uniform(0.0, 0.05);
      for (auto& l : img.labels) {
        if (rng.bernoulli(noise)) l = random_class(rng, true);
      }
      break;
    }
    case Texture::kCombs: {
      const ColourClass c = random_class(rng, false);
      const int gap = random_in(rng, 1, 3);
      for (int x = 0; x < width; x += gap + 1) {
        const int top = random_in(rng, 0, height - 1);
        for (int y = top; y < height; ++y) img.at(x, y) = c;
      }
      // The spine, sometimes broken so some teeth stay apart.
      for (int x = 0; x < width; ++x) {
        if (rng.bernoulli(0.9)) img.at(x, height - 1) = c;
      }
      break;
    }
  }
  return img;
}

BlobList flood_fill_blobs(const LabelImageView& image, uint32_t min_pixel_count) {
  const int w = image.width, h = image.height;
  std::vector<bool> seen(static_cast<size_t>(w) * h, false);
  std::vector<std::pair<int, int>> stack;
  BlobList found;  // in raster order of first pixel
  for (int y0 = 0; y0 < h; ++y0) {
    for (int x0 = 0; x0 < w; ++x0) {
      const ColourClass c = image.at(x0, y0);
      if (c == ColourClass::kUnclassified || seen[static_cast<size_t>(y0) * w + x0]) continue;
      Blob b;
      b.colour = c;
      b.x_min_px = b.x_max_px = x0;
      b.y_min_px = b.y_max_px = y0;
      double sx = 0, sy = 0;
      seen[static_cast<size_t>(y0) * w + x0] = true;
      stack.assign(1, {x0, y0});
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++b.pixel_count;
        sx += x + 0.5;
        sy += y + 0.5;
        b.x_min_px = std::min(b.x_min_px, x);
        b.x_max_px = std::max(b.x_max_px, x);
        b.y_min_px = std::min(b.y_min_px, y);
        b.y_max_px = std::max(b.y_max_px, y);
        const int nx[4] = {x - 1, x + 1, x, x};
        const int ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || nx[k] >= w || ny[k] < 0 || ny[k] >= h) continue;
          const size_t i = static_cast<size_t>(ny[k]) * w + nx[k];
          if (seen[i] || image.at(nx[k], ny[k]) != c) continue;
          seen[i] = true;
          stack.push_back({nx[k], ny[k]});
        }
      }
      b.centroid_x_px = sx / b.pixel_count;
      b.centroid_y_px = sy / b.pixel_count;
      if (b.pixel_count >= min_pixel_count) found.push_back(b);
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const Blob& a, const Blob& b) { return a.colour < b.colour; });
  return found;
}

std::string describe(const Blob& b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %upx [%d..%d]x[%d..%d] c=(%.6f,%.6f)", colour_class_name(b.colour), b.pixel_count,
                b.x_min_px, b.x_max_px, b.y_min_px, b.y_max_px, b.centroid_x_px, b.centroid_y_px);
  return buf;
}

}  // namespace legged::robot::vision::testing
