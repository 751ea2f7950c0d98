// The colour-table trainer on rendered frames: held-out accuracy at full and
// 70 % light (scored with robot/vision's classify_image), determinism, and
// the labelled frame-set files.
#include "tools/colour_trainer/trainer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tools/frames/frame_set.h"
#include "tools/frames/render_set.h"

namespace legged::tools {
namespace {

using robot::vision::ColourTable;

class ColourTrainerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const FieldModel field;
    const RobotModel model;
    RenderSetParams p;
    p.frames = 300;
    p.seed = 2000;
    p.lighting = {1.0, 0.85, 0.7};
    auto set = render_frame_set(field, model, p);
    ASSERT_TRUE(set.ok()) << set.status().message();
    TrainingPixels pixels(TrainerParams().plane_boundaries);
    for (const LabelledFrame& f : set.value().frames) pixels.add(f.yuv.data(), f.labels.data(), f.labels.size());
    auto table = train_colour_table(pixels, TrainerParams(), &report_);
    ASSERT_TRUE(table.ok()) << table.status().message();
    table_ = new ColourTable(std::move(table.value()));
  }
  static void TearDownTestSuite() {
    delete table_;
    table_ = nullptr;
  }

  static Accuracy held_out(double lighting) {
    const FieldModel field;
    const RobotModel model;
    RenderSetParams p;
    p.frames = 100;
    p.seed = 77;  // another seed: other poses, other noise
    p.lighting = {lighting};
    auto set = render_frame_set(field, model, p);
    EXPECT_TRUE(set.ok());
    Accuracy a;
    for (const LabelledFrame& f : set.value().frames) {
      a.add(score_image(*table_, f.yuv.data(), f.labels.data(), set.value().width, set.value().height));
    }
    return a;
  }

  static void print(const char* what, const Accuracy& a) {
    std::printf("%s: all pixels %.2f %%, coloured pixels %.2f %%\n", what, 100 * a.overall(), 100 * a.of_colours());
    for (int c = 0; c < kColourClassCount; ++c) {
      std::printf("  %-13s %8llu px %7.2f %%\n", colour_class_name(static_cast<ColourClass>(c)),
                  static_cast<unsigned long long>(a.total[c]), 100 * a.of_class(static_cast<ColourClass>(c)));
    }
  }

  static ColourTable* table_;
  static TrainReport report_;
};

ColourTable* ColourTrainerTest::table_ = nullptr;
TrainReport ColourTrainerTest::report_;

TEST_F(ColourTrainerTest, ClassifiesHeldOutPixelsAtFullLight) {
  ASSERT_NE(table_, nullptr);
  const Accuracy a = held_out(1.0);
  print("held-out, lighting 1.0", a);
  EXPECT_GE(a.overall(), 0.97);
}

TEST_F(ColourTrainerTest, ClassifiesHeldOutPixelsAtSeventyPercentLight) {
  ASSERT_NE(table_, nullptr);
  const Accuracy a = held_out(0.7);
  print("held-out, lighting 0.7", a);
  EXPECT_GE(a.overall(), 0.90);
}

TEST_F(ColourTrainerTest, OverlapsAreDroppedAndTheBallIsLearnt) {
  ASSERT_NE(table_, nullptr);
  EXPECT_GT(report_.polygons, 20);
  EXPECT_GT(report_.cells_classified, 1000u);
  // The ball's full-light colour and the carpet's are classified as such;
  // neutral grey (no chroma) is nothing.
  EXPECT_EQ(table_->classify(147, 56, 201), ColourClass::kOrange);
  EXPECT_EQ(table_->classify(117, 101, 95), ColourClass::kFieldGreen);
  EXPECT_EQ(table_->classify(120, 128, 128), ColourClass::kUnclassified);
}

TEST(ColourTrainer, SameFramesGiveTheSameTable) {
  const FieldModel field;
  const RobotModel model;
  RenderSetParams p;
  p.frames = 20;
  p.seed = 5;
  auto set = render_frame_set(field, model, p);
  ASSERT_TRUE(set.ok());
  auto train = [&] {
    TrainingPixels px(TrainerParams().plane_boundaries);
    for (const LabelledFrame& f : set.value().frames) px.add(f.yuv.data(), f.labels.data(), f.labels.size());
    return train_colour_table(px, TrainerParams()).value();
  };
  EXPECT_EQ(train().serialise(), train().serialise());
  EXPECT_EQ(render_frame_set(field, model, p).value().frames[7].yuv, set.value().frames[7].yuv);
}

// Light growth adds each pixel dimmed by every factor, with its chroma
// anywhere between scaled by the factor and kept.
TEST(ColourTrainer, LightGrowthAddsDimmedPixelsOverTheChromaBand) {
  TrainingPixels pixels(ColourTable::default_plane_boundaries());
  const uint8_t yuv[3] = {200, 178, 98};  // chroma (+50, -30)
  const ColourClass label[1] = {ColourClass::kOrange};
  LightGrowth growth;
  growth.factors = {0.5};
  growth.chroma_samples = 3;  // s = 0.5, 0.75, 1
  add_with_light_growth(&pixels, yuv, label, 1, growth);
  EXPECT_EQ(pixels.pixel_count(), 6u);
  const int bright = ColourTable().plane_of(200), dim = ColourTable().plane_of(100);
  const auto* b = pixels.histogram(bright, ColourClass::kOrange);
  ASSERT_NE(b, nullptr);
  // The training light weighs as much as the dimmer one: three samples each.
  EXPECT_EQ((*b)[(178u << 8) + 98], 3u);
  const auto* d = pixels.histogram(dim, ColourClass::kOrange);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ((*d)[(153u << 8) + 113], 1u);  // s = 0.5: (+25, -15)
  EXPECT_EQ((*d)[(166u << 8) + 106], 1u);  // s = 0.75: (+37.5, -22.5), rounded
  EXPECT_EQ((*d)[(178u << 8) + 98], 1u);   // s = 1: the chroma kept

  growth.factors = {1.0};
  EXPECT_NE(light_growth_problem(growth), "");
  growth.factors = {0.5};
  growth.chroma_samples = 1;
  EXPECT_NE(light_growth_problem(growth), "");
}

// A dimmed colour on a cell the training light showed as background: each
// light weighs the same, so background seen twice at the training light
// outweighs a white pixel dimmed onto that cell, and background seen once
// ties with it (a tie keeps the colour).
TEST(ColourTrainer, LightGrowthWeighsTheTrainingLightAsMuchAsEachDimmerLight) {
  LightGrowth growth;
  growth.factors = {0.5};
  growth.chroma_samples = 3;
  TrainerParams params;
  params.min_pixels = 1;
  params.margin = 0.0;
  params.outlier_fraction = 0.0;
  for (const auto& [background_pixels, want] :
       {std::pair{2, ColourClass::kUnclassified}, std::pair{1, ColourClass::kWhite}}) {
    TrainingPixels pixels(params.plane_boundaries);
    std::vector<uint8_t> yuv = {200, 128, 128};
    std::vector<ColourClass> labels = {ColourClass::kWhite};
    for (int i = 0; i < background_pixels; ++i) {
      yuv.insert(yuv.end(), {100, 128, 128});
      labels.push_back(ColourClass::kUnclassified);
    }
    add_with_light_growth(&pixels, yuv.data(), labels.data(), labels.size(), growth);
    const auto table = train_colour_table(pixels, params);
    ASSERT_TRUE(table.ok());
    EXPECT_EQ(table->classify(100, 128, 128), want) << background_pixels << " background pixels";
    EXPECT_EQ(table->classify(200, 128, 128), ColourClass::kWhite);
  }
}

// Negative evidence with a margin clears a class's cells that background
// pixels merely came near; without it only the cells they fell in.
TEST(ColourTrainer, NegativeMarginClearsCellsNextToTheBackground) {
  TrainingPixels pixels(ColourTable::default_plane_boundaries());
  std::vector<uint8_t> yuv;
  std::vector<ColourClass> labels;
  for (int du = -3; du <= 3; ++du) {
    for (int dv = -3; dv <= 3; ++dv) {
      yuv.insert(yuv.end(), {150, static_cast<uint8_t>(60 + du), static_cast<uint8_t>(200 + dv)});
      labels.push_back(ColourClass::kOrange);
    }
  }
  for (int i = 0; i < 40; ++i) {  // background right beside the orange patch
    yuv.insert(yuv.end(), {150, 66, 200});
    labels.push_back(ColourClass::kUnclassified);
  }
  pixels.add(yuv.data(), labels.data(), labels.size());
  TrainerParams params;
  params.outlier_fraction = 0.0;
  params.margin = 0.0;
  const auto plain = train_colour_table(pixels, params);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->classify(150, 63, 200), ColourClass::kOrange);
  params.negative_margin = 3;
  const auto wide = train_colour_table(pixels, params);
  ASSERT_TRUE(wide.ok());
  EXPECT_EQ(wide->classify(150, 63, 200), ColourClass::kUnclassified);
  EXPECT_EQ(wide->classify(150, 62, 200), ColourClass::kOrange);
}

// The grown table only fills what the measured one left unclassified.
TEST(ColourTrainer, TheMeasuredTableWinsOverTheGrownOne) {
  ColourTable measured, grown;
  measured.set(3, 10, 20, ColourClass::kOrange);
  grown.set(3, 10, 20, ColourClass::kPink);
  grown.set(3, 11, 20, ColourClass::kPink);
  const auto merged = fill_unclassified_cells(measured, grown);
  ASSERT_TRUE(merged.ok());
  EXPECT_EQ(merged->at(3, 10, 20), ColourClass::kOrange);
  EXPECT_EQ(merged->at(3, 11, 20), ColourClass::kPink);
  EXPECT_EQ(merged->at(3, 12, 20), ColourClass::kUnclassified);
  const auto other = ColourTable::create({0, 128, 256});
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(fill_unclassified_cells(measured, *other).ok());
}

TEST(ColourTrainer, RejectsBadParameters) {
  TrainingPixels px(TrainerParams().plane_boundaries);
  TrainerParams bad;
  bad.outlier_fraction = 0.7;
  auto t = train_colour_table(px, bad);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message().rfind("trainer: ", 0), 0u);
}

class FrameSetFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("legged_frames_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(FrameSetFiles, RoundTripKeepsPixelsLabelsAndObjects) {
  const FieldModel field;
  const RobotModel model;
  RenderSetParams p;
  p.frames = 4;
  p.lighting = {1.0, 0.7};
  auto set = render_frame_set(field, model, p);
  ASSERT_TRUE(set.ok());
  ASSERT_TRUE(write_frame_set(dir_.string(), set.value()).ok());
  EXPECT_EQ(std::filesystem::file_size(dir_ / "frame_0001.yuv"), 88u * 60u * 3u);
  EXPECT_EQ(std::filesystem::file_size(dir_ / "frame_0001.labels"), 88u * 60u);
  auto back = read_frame_set(dir_.string());
  ASSERT_TRUE(back.ok()) << back.status().message();
  ASSERT_EQ(back.value().frames.size(), 4u);
  EXPECT_EQ(back.value().width, 88);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(back.value().frames[i].yuv, set.value().frames[i].yuv);
    EXPECT_EQ(back.value().frames[i].labels, set.value().frames[i].labels);
    EXPECT_EQ(back.value().frames[i].lighting, i % 2 == 0 ? 1.0 : 0.7);
    EXPECT_TRUE(back.value().frames[i].meta["objects"].is_array());
  }
}

TEST_F(FrameSetFiles, TruncatedOrInvalidFramesAreRefusedWithTheirPath) {
  const FieldModel field;
  const RobotModel model;
  RenderSetParams p;
  p.frames = 2;
  auto set = render_frame_set(field, model, p);
  ASSERT_TRUE(write_frame_set(dir_.string(), set.value()).ok());
  std::filesystem::resize_file(dir_ / "frame_0001.yuv", 100);
  auto r = read_frame_set(dir_.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("frame_0001.yuv"), std::string::npos) << r.status().message();

  ASSERT_TRUE(write_frame_set(dir_.string(), set.value()).ok());
  {
    std::fstream f(dir_ / "frame_0000.labels", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(10);
    f.put(static_cast<char>(42));
  }
  r = read_frame_set(dir_.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("invalid colour class 42"), std::string::npos) << r.status().message();

  std::filesystem::remove(dir_ / "index.json");
  r = read_frame_set(dir_.string());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("index.json"), std::string::npos);
}

}  // namespace
}  // namespace legged::tools
