// Blob formation against a flood-fill reference, on hand-made and seeded
// random label images, plus the no-allocation-after-warm-up promise.
#include "robot/vision/blob_former.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <tuple>

#include "tests/unit/robot/vision/label_images.h"

// Counts global allocations so a test can assert a call made none. Every
// non-aligned form is replaced, so new and delete always pair malloc/free.
// GCC, inlining these into gtest's `new Test` at -O2 with sanitizers, takes
// the free() for a mismatch with the new-expression (-Wmismatched-new-delete):
// a false alarm, since both sides are these functions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {  // std::stable_sort's buffer
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace legged::robot::vision {
namespace {

using testing::describe;
using testing::flood_fill_blobs;
using testing::LabelImage;
using testing::random_label_image;
using testing::Texture;

constexpr ColourClass U = ColourClass::kUnclassified;
constexpr ColourClass O = ColourClass::kOrange;
constexpr ColourClass B = ColourClass::kBlue;

LabelImage image_of(int w, int h, std::vector<ColourClass> labels) { return {w, h, std::move(labels)}; }

auto key(const Blob& b) {
  return std::make_tuple(b.colour, b.y_min_px, b.x_min_px, b.y_max_px, b.x_max_px, b.pixel_count, b.centroid_x_px,
                         b.centroid_y_px);
}

bool same_blob(const Blob& a, const Blob& b) {
  return a.colour == b.colour && a.pixel_count == b.pixel_count && a.x_min_px == b.x_min_px &&
         a.x_max_px == b.x_max_px && a.y_min_px == b.y_min_px && a.y_max_px == b.y_max_px &&
         std::abs(a.centroid_x_px - b.centroid_x_px) < 1e-9 && std::abs(a.centroid_y_px - b.centroid_y_px) < 1e-9;
}

// Same multiset of blobs (order ignored).
::testing::AssertionResult same_multiset(BlobList a, BlobList b) {
  if (a.size() != b.size()) {
    return ::testing::AssertionFailure() << a.size() << " blobs vs " << b.size() << " in the reference";
  }
  auto by_key = [](const Blob& x, const Blob& y) { return key(x) < key(y); };
  std::sort(a.begin(), a.end(), by_key);
  std::sort(b.begin(), b.end(), by_key);
  for (size_t i = 0; i < a.size(); ++i) {
    if (!same_blob(a[i], b[i])) {
      return ::testing::AssertionFailure()
             << "blob " << i << ": " << describe(a[i]) << " vs reference " << describe(b[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

// Same blobs in the same (documented) order.
::testing::AssertionResult same_sequence(const BlobList& a, const BlobList& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size();
  for (size_t i = 0; i < a.size(); ++i) {
    if (!same_blob(a[i], b[i])) {
      return ::testing::AssertionFailure() << "position " << i << ": " << describe(a[i]) << " vs " << describe(b[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(BlobFormer, SinglePixelHasInclusiveBoundsAndPixelCentreCentroid) {
  const LabelImage img = image_of(5, 3,
                                  {U, U, U, U, U,  //
                                   U, U, U, O, U,  //
                                   U, U, U, U, U});
  BlobFormer former;
  const BlobList& blobs = former.form(img.view());
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].colour, O);
  EXPECT_EQ(blobs[0].pixel_count, 1u);
  EXPECT_EQ(blobs[0].x_min_px, 3);
  EXPECT_EQ(blobs[0].x_max_px, 3);
  EXPECT_EQ(blobs[0].y_min_px, 1);
  EXPECT_EQ(blobs[0].y_max_px, 1);
  EXPECT_DOUBLE_EQ(blobs[0].centroid_x_px, 3.5);
  EXPECT_DOUBLE_EQ(blobs[0].centroid_y_px, 1.5);
}

TEST(BlobFormer, DiagonalNeighboursAreSeparateBlobs) {
  const LabelImage img = image_of(2, 2,
                                  {O, U,  //
                                   U, O});
  BlobFormer former;
  EXPECT_EQ(former.form(img.view()).size(), 2u);
}

TEST(BlobFormer, UShapeMergesWhenItsArmsMeetBelow) {
  // Two arms that are separate runs until the last row joins them.
  const LabelImage img = image_of(5, 4, {O, U, B, U, O,  //
                                         O, U, B, U, O,  //
                                         O, U, U, U, O,  //
                                         O, O, O, O, O});
  BlobFormer former;
  const BlobList& blobs = former.form(img.view());
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(blobs[0].colour, O);
  EXPECT_EQ(blobs[0].pixel_count, 11u);
  EXPECT_EQ(blobs[0].width_px(), 5);
  EXPECT_EQ(blobs[0].height_px(), 4);
  EXPECT_EQ(blobs[1].colour, B);
  EXPECT_EQ(blobs[1].pixel_count, 2u);
}

TEST(BlobFormer, UnclassifiedFormsNoBlobs) {
  const LabelImage img = image_of(4, 4, std::vector<ColourClass>(16, U));
  BlobFormer former;
  EXPECT_TRUE(former.form(img.view()).empty());
  EXPECT_TRUE(former.form({nullptr, 0, 0}).empty());
}

TEST(BlobFormer, OrdersByColourThenFirstPixel) {
  const LabelImage img = image_of(4, 2,
                                  {B, U, O, U,  //
                                   U, O, U, B});
  BlobFormer former;
  const BlobList& blobs = former.form(img.view());
  ASSERT_EQ(blobs.size(), 4u);
  EXPECT_EQ(blobs[0].colour, O);  // orange (1) before blue (2)
  EXPECT_EQ(blobs[0].x_min_px, 2);
  EXPECT_EQ(blobs[1].colour, O);
  EXPECT_EQ(blobs[1].x_min_px, 1);
  EXPECT_EQ(blobs[2].colour, B);
  EXPECT_EQ(blobs[2].y_min_px, 0);
  EXPECT_EQ(blobs[3].colour, B);
  EXPECT_EQ(blobs[3].y_min_px, 1);
}

TEST(BlobFormer, MinimumPixelCountDropsSmallerBlobs) {
  const LabelImage img = image_of(6, 1, {O, U, O, O, U, O});
  BlobFormer former;
  EXPECT_EQ(former.form(img.view()).size(), 3u);
  const BlobList& big = former.form(img.view(), 2);
  ASSERT_EQ(big.size(), 1u);
  EXPECT_EQ(big[0].pixel_count, 2u);
}

TEST(BlobFormer, LongRunsAcrossWordBoundariesAreExact) {
  // Run ends at every offset within the eight-pixel words.
  for (int w = 1; w <= 40; ++w) {
    for (int split = 0; split <= w; ++split) {
      LabelImage img = image_of(w, 1, std::vector<ColourClass>(w, O));
      for (int x = split; x < w; ++x) img.at(x, 0) = B;
      BlobFormer former;
      EXPECT_TRUE(same_sequence(former.form(img.view()), flood_fill_blobs(img.view())))
          << "width " << w << " split " << split;
    }
  }
}

// The property test: 400 seeded images of every texture and of sizes from
// 1x1 to 176x120 give the reference's blobs, as a multiset and in order.
TEST(BlobFormer, MatchesFloodFillOnSeededRandomImages) {
  RngStream rng(20000, 7);
  BlobFormer former;  // reused: stale buffers must not leak between images
  const int sizes[][2] = {{1, 1}, {1, 120}, {176, 1}, {2, 2}, {88, 60}, {176, 120}, {9, 7}, {64, 1}};
  for (int i = 0; i < 400; ++i) {
    int w, h;
    if (i < 40) {
      w = sizes[i % 8][0];
      h = sizes[i % 8][1];
    } else {
      w = 1 + static_cast<int>(rng.below(176));
      h = 1 + static_cast<int>(rng.below(120));
    }
    const auto texture = static_cast<Texture>(i % testing::kTextureCount);
    const LabelImage img = random_label_image(w, h, texture, rng);
    const uint32_t min_count = i % 7 == 0 ? 1 + static_cast<uint32_t>(rng.below(6)) : 1;
    const BlobList expected = flood_fill_blobs(img.view(), min_count);
    const BlobList& got = former.form(img.view(), min_count);
    ASSERT_TRUE(same_multiset(got, expected))
        << "image " << i << " " << w << "x" << h << " " << testing::texture_name(texture) << " min " << min_count;
    ASSERT_TRUE(same_sequence(got, expected)) << "order, image " << i;
  }
}

TEST(BlobFormer, AllocatesNothingAfterWarmUp) {
  RngStream rng(5, 5);
  const LabelImage busy = random_label_image(176, 120, Texture::kNoise, rng);
  const LabelImage calm = random_label_image(176, 120, Texture::kRegions, rng);
  BlobFormer former;
  former.form(busy.view());  // warm-up on the busier image
  const long before = g_allocations.load();
  size_t n = 0;
  for (int k = 0; k < 3; ++k) n += former.form(calm.view()).size() + former.form(busy.view()).size();
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(n, 0u);
}

TEST(BlobFormer, ReserveMakesEvenTheFirstCallAllocationFree) {
  RngStream rng(6, 6);
  const LabelImage img = random_label_image(88, 60, Texture::kTwoColours, rng);
  BlobFormer former;
  former.reserve(88, 60);
  const long before = g_allocations.load();
  const size_t n = former.form(img.view()).size();
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(n, 0u);
}

}  // namespace
}  // namespace legged::robot::vision
