#include "robot/vision/blob_former.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

namespace legged::robot::vision {
namespace {

// The end (exclusive) of the run of `c` that continues at x, in a row of
// `width` bytes.
inline int run_end(const uint8_t* row, int x, int width, uint8_t c) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ && defined(__GNUC__)
  const uint64_t pattern = 0x0101010101010101ULL * c;
  while (x + 8 <= width) {
    uint64_t word;
    std::memcpy(&word, row + x, sizeof word);
    const uint64_t diff = word ^ pattern;
    if (diff != 0) return x + (__builtin_ctzll(diff) >> 3);
    x += 8;
  }
#endif
  while (x < width && row[x] == c) ++x;
  return x;
}

}  // namespace

void BlobFormer::reserve(int width, int height) {
  if (width <= 0 || height <= 0) return;
  const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
  runs_.reserve(pixels);
  parent_.reserve(pixels);
  row_start_.reserve(static_cast<size_t>(height) + 1);
  acc_.reserve(pixels);
  blobs_.reserve(pixels);
}

void BlobFormer::cut_row(const uint8_t* row, int width) {
  int x = 0;
  while (x < width) {
    const uint8_t c = row[x];
    const int end = run_end(row, x + 1, width, c);
    if (c != static_cast<uint8_t>(ColourClass::kUnclassified)) {
      parent_.push_back(static_cast<int32_t>(runs_.size()));
      runs_.push_back({x, end - 1, c});
    }
    x = end;
  }
}

int32_t BlobFormer::find(int32_t i) {
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];  // path halving keeps parent <= index
    i = parent_[i];
  }
  return i;
}

void BlobFormer::unite(int32_t a, int32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (a < b) {
    parent_[b] = a;
  } else {
    parent_[a] = b;
  }
}

void BlobFormer::join_rows(int32_t prev_begin, int32_t prev_end, int32_t cur_begin, int32_t cur_end) {
  int32_t j = prev_begin;
  for (int32_t i = cur_begin; i < cur_end; ++i) {
    const Run& r = runs_[i];
    while (j < prev_end && runs_[j].x1 < r.x0) ++j;
    // Runs of the row above that overlap [x0, x1]; the last may overlap the
    // next run too, so j stays on it.
    for (int32_t k = j; k < prev_end && runs_[k].x0 <= r.x1; ++k) {
      if (runs_[k].colour == r.colour) unite(k, i);
    }
  }
}

const BlobList& BlobFormer::form(const LabelImageView& labels, uint32_t min_pixel_count) {
  runs_.clear();
  parent_.clear();
  blobs_.clear();
  const int w = labels.width, h = labels.height;
  if (w <= 0 || h <= 0 || labels.data == nullptr) return blobs_;
  row_start_.resize(static_cast<size_t>(h) + 1);
  const auto* pixels = reinterpret_cast<const uint8_t*>(labels.data);

  // Pass 1: runs and unions with the row above.
  for (int y = 0; y < h; ++y) {
    row_start_[y] = static_cast<int32_t>(runs_.size());
    cut_row(pixels + static_cast<size_t>(y) * w, w);
    if (y > 0) join_rows(row_start_[y - 1], row_start_[y], row_start_[y], static_cast<int32_t>(runs_.size()));
  }
  row_start_[h] = static_cast<int32_t>(runs_.size());

  // Pass 2 (over runs): parent -> compact blob id. Every parent index is
  // lower than its run's, so it already holds its set's id.
  const int32_t n = static_cast<int32_t>(runs_.size());
  int32_t blob_count = 0;
  for (int32_t i = 0; i < n; ++i) parent_[i] = parent_[i] == i ? blob_count++ : parent_[parent_[i]];

  // Pass 3 (over runs): per-blob sums.
  constexpr int32_t kMaxInt = std::numeric_limits<int32_t>::max();
  acc_.assign(static_cast<size_t>(blob_count), Acc{0, 0, 0, kMaxInt, -1, kMaxInt, -1, 0});
  for (int y = 0; y < h; ++y) {
    for (int32_t i = row_start_[y]; i < row_start_[y + 1]; ++i) {
      const Run& r = runs_[i];
      Acc& a = acc_[parent_[i]];
      const uint32_t len = static_cast<uint32_t>(r.x1 - r.x0 + 1);
      a.count += len;
      a.sum_2x += static_cast<uint64_t>(r.x0 + r.x1) * len;
      a.sum_y += static_cast<uint64_t>(y) * len;
      a.x_min = std::min(a.x_min, r.x0);
      a.x_max = std::max(a.x_max, r.x1);
      a.y_min = std::min(a.y_min, y);
      a.y_max = y;  // rows arrive in order
      a.colour = r.colour;
    }
  }

  // Counting sort by colour; ids are already in first-run order.
  std::array<uint32_t, 257> offset{};
  for (const Acc& a : acc_) {
    if (a.count >= min_pixel_count) ++offset[a.colour + 1];
  }
  for (int c = 1; c <= 256; ++c) offset[c] += offset[c - 1];
  blobs_.resize(offset[256]);
  for (const Acc& a : acc_) {
    if (a.count < min_pixel_count) continue;
    Blob& b = blobs_[offset[a.colour]++];
    b.colour = static_cast<ColourClass>(a.colour);
    b.pixel_count = a.count;
    b.x_min_px = a.x_min;
    b.x_max_px = a.x_max;
    b.y_min_px = a.y_min;
    b.y_max_px = a.y_max;
    b.centroid_x_px = static_cast<double>(a.sum_2x) / (2.0 * a.count) + 0.5;
    b.centroid_y_px = static_cast<double>(a.sum_y) / a.count + 0.5;
  }
  return blobs_;
}

}  // namespace legged::robot::vision
