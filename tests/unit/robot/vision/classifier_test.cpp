// Whole-image classification: the label image is the per-pixel look-up.
#include "robot/vision/classifier.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/core/rng.h"

namespace legged::robot::vision {
namespace {

TEST(ClassifyImage, EachLabelIsThePixelsTableLookUp) {
  ColourTable table;
  RngStream rng(3, 3);
  for (int p = 0; p < table.plane_count(); ++p) {
    for (int k = 0; k < 40; ++k) {
      const auto u = static_cast<uint8_t>(rng.below(240)), v = static_cast<uint8_t>(rng.below(240));
      table.fill(p, u, static_cast<uint8_t>(u + 15), v, static_cast<uint8_t>(v + 15),
                 static_cast<ColourClass>(1 + rng.below(kColourClassCount - 1)));
    }
  }
  const int w = 88, h = 60;
  std::vector<uint8_t> yuv(static_cast<size_t>(w) * h * 3);
  for (auto& b : yuv) b = static_cast<uint8_t>(rng.below(256));
  std::vector<ColourClass> labels;
  classify_image(table, {yuv.data(), w, h}, &labels);
  ASSERT_EQ(labels.size(), static_cast<size_t>(w) * h);
  int classified = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    ASSERT_EQ(labels[i], table.classify(yuv[3 * i], yuv[3 * i + 1], yuv[3 * i + 2])) << "pixel " << i;
    classified += labels[i] != ColourClass::kUnclassified;
  }
  // Both kinds occur, so the comparison above means something.
  EXPECT_GT(classified, 100);
  EXPECT_LT(classified, w * h - 100);
}

TEST(ClassifyImage, SameChromaInDifferentPlanesGivesDifferentLabels) {
  ColourTable table;
  table.set(table.plane_of(30), 120, 160, ColourClass::kRobotBlue);
  table.set(table.plane_of(200), 120, 160, ColourClass::kBlue);
  const uint8_t yuv[] = {30, 120, 160, 200, 120, 160, 100, 120, 160};
  ColourClass labels[3];
  classify_image(table, {yuv, 3, 1}, labels);
  EXPECT_EQ(labels[0], ColourClass::kRobotBlue);
  EXPECT_EQ(labels[1], ColourClass::kBlue);
  EXPECT_EQ(labels[2], ColourClass::kUnclassified);
}

}  // namespace
}  // namespace legged::robot::vision
