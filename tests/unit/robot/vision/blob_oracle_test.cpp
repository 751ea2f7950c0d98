// Blob formation against an independent oracle: OpenCV's
// connectedComponentsWithStats (4-connectivity) on each colour's mask.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <vector>

#include "robot/vision/blob_former.h"
#include "tests/unit/robot/vision/label_images.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace legged::robot::vision {
namespace {

using testing::LabelImage;
using testing::Texture;

// One component as OpenCV reports it, in OpenCV's conventions (centroid the
// mean pixel index, no half-pixel shift).
struct Component {
  int left, top, width, height, area;
  double cx, cy;
  auto key() const { return std::make_tuple(top, left, width, height, area, cx, cy); }
};

std::vector<Component> opencv_components(const LabelImage& img, ColourClass c) {
  cv::Mat labels(img.height, img.width, CV_8UC1, const_cast<ColourClass*>(img.labels.data()));
  cv::Mat mask = labels == static_cast<uint8_t>(c);
  cv::Mat ids, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, ids, stats, centroids, 4, CV_32S);
  std::vector<Component> out;
  for (int i = 1; i < n; ++i) {  // 0 is the background
    out.push_back({stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                   stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT),
                   stats.at<int>(i, cv::CC_STAT_AREA), centroids.at<double>(i, 0), centroids.at<double>(i, 1)});
  }
  return out;
}

std::vector<Component> our_components(const BlobList& blobs, ColourClass c) {
  std::vector<Component> out;
  for (const Blob& b : blobs) {
    if (b.colour != c) continue;
    out.push_back({b.x_min_px, b.y_min_px, b.width_px(), b.height_px(), static_cast<int>(b.pixel_count),
                   b.centroid_x_px - 0.5, b.centroid_y_px - 0.5});
  }
  return out;
}

TEST(BlobFormerOracle, MatchesOpenCvConnectedComponentsPerColour) {
  RngStream rng(2000, 42);
  BlobFormer former;
  int compared_components = 0;
  for (int i = 0; i < 120; ++i) {
    const int w = 1 + static_cast<int>(rng.below(176)), h = 1 + static_cast<int>(rng.below(120));
    const auto texture = static_cast<Texture>(i % testing::kTextureCount);
    const LabelImage img = testing::random_label_image(w, h, texture, rng);
    const BlobList& blobs = former.form(img.view());
    for (int c = 1; c < kColourClassCount; ++c) {
      const auto colour = static_cast<ColourClass>(c);
      std::vector<Component> want = opencv_components(img, colour);
      std::vector<Component> got = our_components(blobs, colour);
      ASSERT_EQ(got.size(), want.size()) << "image " << i << " " << w << "x" << h << " "
                                         << testing::texture_name(texture) << ", " << colour_class_name(colour);
      auto by_key = [](const Component& a, const Component& b) { return a.key() < b.key(); };
      std::sort(want.begin(), want.end(), by_key);
      std::sort(got.begin(), got.end(), by_key);
      for (size_t k = 0; k < got.size(); ++k) {
        SCOPED_TRACE(::testing::Message() << "image " << i << ", " << colour_class_name(colour) << " #" << k);
        EXPECT_EQ(got[k].left, want[k].left);
        EXPECT_EQ(got[k].top, want[k].top);
        EXPECT_EQ(got[k].width, want[k].width);
        EXPECT_EQ(got[k].height, want[k].height);
        EXPECT_EQ(got[k].area, want[k].area);
        EXPECT_NEAR(got[k].cx, want[k].cx, 1e-9);
        EXPECT_NEAR(got[k].cy, want[k].cy, 1e-9);
      }
      compared_components += static_cast<int>(got.size());
    }
  }
  EXPECT_GT(compared_components, 1000);
}

}  // namespace
}  // namespace legged::robot::vision
