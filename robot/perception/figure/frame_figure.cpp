#include "robot/perception/figure/frame_figure.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::figure {

namespace {

constexpr int kGapPx = 4;          // between panels, in output pixels
constexpr uint32_t kMinOutlinedBlobPx = 4;

uint8_t clamp_byte(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

// Panel `panel`'s image pixel (x, y) filled with `c` over its scale x scale block.
void paint(RgbImage* out, int panel, int panel_w, int scale, int x, int y, const std::array<uint8_t, 3>& c) {
  const int x0 = panel * (panel_w + kGapPx) + x * scale, y0 = y * scale;
  for (int dy = 0; dy < scale; ++dy) {
    for (int dx = 0; dx < scale; ++dx) out->set(x0 + dx, y0 + dy, c[0], c[1], c[2]);
  }
}

// A one-output-pixel rectangle around image pixels [x0..x1] x [y0..y1].
void box(RgbImage* out, int panel, int panel_w, int scale, const Blob& b, const std::array<uint8_t, 3>& c,
         int thickness) {
  const int ox = panel * (panel_w + kGapPx);
  const int left = ox + b.x_min_px * scale, right = ox + (b.x_max_px + 1) * scale - 1;
  const int top = b.y_min_px * scale, bottom = (b.y_max_px + 1) * scale - 1;
  for (int t = 0; t < thickness; ++t) {
    for (int x = left; x <= right; ++x) {
      out->set(x, top + t, c[0], c[1], c[2]);
      out->set(x, bottom - t, c[0], c[1], c[2]);
    }
    for (int y = top; y <= bottom; ++y) {
      out->set(left + t, y, c[0], c[1], c[2]);
      out->set(right - t, y, c[0], c[1], c[2]);
    }
  }
}

}  // namespace

std::array<uint8_t, 3> class_colour(ColourClass c) {
  switch (c) {
    case ColourClass::kOrange: return {255, 128, 0};
    case ColourClass::kBlue: return {30, 60, 255};
    case ColourClass::kYellow: return {255, 230, 0};
    case ColourClass::kPink: return {255, 100, 200};
    case ColourClass::kGreen: return {0, 120, 50};
    case ColourClass::kFieldGreen: return {110, 200, 110};
    case ColourClass::kRobotRed: return {190, 0, 0};
    case ColourClass::kRobotBlue: return {0, 0, 120};
    case ColourClass::kWhite: return {255, 255, 255};
    default: return {0, 0, 0};
  }
}

std::array<uint8_t, 3> yuv_to_rgb(uint8_t y, uint8_t u, uint8_t v) {
  const double cb = u - 128.0, cr = v - 128.0;
  return {clamp_byte(y + 1.402 * cr), clamp_byte(y - 0.344136 * cb - 0.714136 * cr), clamp_byte(y + 1.772 * cb)};
}

RgbImage frame_figure(const FrameFigureInput& in, int scale) {
  scale = std::max(1, scale);
  const int w = in.width_px, h = in.height_px, panel_w = w * scale;
  RgbImage out(3 * panel_w + 2 * kGapPx, h * scale, 64);
  if (w <= 0 || h <= 0) return out;
  const bool have_image = in.image.data && in.image.width == w && in.image.height == h;
  const bool have_labels = in.labels.data && in.labels.width == w && in.labels.height == h;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (have_image) {
        const uint8_t* p = in.image.data + 3 * i;
        paint(&out, 0, panel_w, scale, x, y, yuv_to_rgb(p[0], p[1], p[2]));
      } else {
        paint(&out, 0, panel_w, scale, x, y, {96, 96, 96});
      }
      std::array<uint8_t, 3> c = have_labels ? class_colour(in.labels.data[i]) : std::array<uint8_t, 3>{0, 0, 0};
      paint(&out, 1, panel_w, scale, x, y, c);
      paint(&out, 2, panel_w, scale, x, y, {static_cast<uint8_t>(c[0] / 3), static_cast<uint8_t>(c[1] / 3),
                                              static_cast<uint8_t>(c[2] / 3)});
    }
  }
  if (!in.blobs) return out;
  const BlobList& blobs = *in.blobs;
  if (!have_labels) {  // blob mode: the blobs are all there is
    for (const Blob& b : blobs) {
      for (int y = b.y_min_px; y <= b.y_max_px; ++y) {
        for (int x = b.x_min_px; x <= b.x_max_px; ++x) paint(&out, 1, panel_w, scale, x, y, class_colour(b.colour));
      }
    }
  }
  for (const Blob& b : blobs) {
    if (b.pixel_count >= kMinOutlinedBlobPx) box(&out, 2, panel_w, scale, b, {128, 128, 128}, 1);
  }
  if (!in.percepts) return out;
  const Percepts& p = *in.percepts;
  auto mark = [&](int index, const std::array<uint8_t, 3>& c) {
    if (index >= 0 && index < static_cast<int>(blobs.size())) box(&out, 2, panel_w, scale, blobs[index], c, 2);
  };
  for (const BeaconPercept& b : p.beacons) {
    mark(b.object.blob_index, class_colour(ColourClass::kPink));
    if (b.partner_blob_index >= 0 && b.partner_blob_index < static_cast<int>(blobs.size())) {
      mark(b.partner_blob_index, class_colour(blobs[b.partner_blob_index].colour));
    }
  }
  if (p.yellow_goal.seen) mark(p.yellow_goal.blob_index, class_colour(ColourClass::kYellow));
  if (p.blue_goal.seen) mark(p.blue_goal.blob_index, class_colour(ColourClass::kBlue));
  if (p.ball.seen) mark(p.ball.blob_index, class_colour(ColourClass::kOrange));
  return out;
}

}  // namespace legged::robot::figure
