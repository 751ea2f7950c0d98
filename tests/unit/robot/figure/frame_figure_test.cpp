// The Figure-7 pictures of robot --dump and legged view-frame: the PNG
// writer's bytes decode (zlib) back to the pixels with valid chunk CRCs, and
// the figure puts the camera image, the class colours and the recognised
// objects' boxes where they belong.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "robot/core/team_config.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/figure/frame_dumper.h"
#include "robot/perception/figure/frame_figure.h"
#include "robot/perception/figure/png_writer.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::robot::figure {
namespace {

uint32_t be32(const uint8_t* p) { return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3]; }

// Parses the PNG back: checks signature and chunk CRCs, inflates IDAT,
// removes the filter bytes (all must be 0, as written).
RgbImage decode(const std::vector<uint8_t>& png) {
  const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(sig, sig + 8, png.begin()));
  size_t at = 8;
  int w = 0, h = 0;
  std::vector<uint8_t> idat;
  while (at + 12 <= png.size()) {
    const uint32_t len = be32(&png[at]);
    const std::string type(png.begin() + at + 4, png.begin() + at + 8);
    const uint32_t crc = be32(&png[at + 8 + len]);
    EXPECT_EQ(crc, crc32(0L, &png[at + 4], 4 + len)) << type;
    const uint8_t* data = &png[at + 8];
    if (type == "IHDR") {
      w = static_cast<int>(be32(data));
      h = static_cast<int>(be32(data + 4));
      EXPECT_EQ(data[8], 8);
      EXPECT_EQ(data[9], 2);
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + len);
    }
    at += 12 + len;
  }
  EXPECT_EQ(at, png.size());
  std::vector<uint8_t> raw(static_cast<size_t>(w * 3 + 1) * h);
  uLongf raw_size = raw.size();
  EXPECT_EQ(uncompress(raw.data(), &raw_size, idat.data(), idat.size()), Z_OK);
  EXPECT_EQ(raw_size, raw.size());
  RgbImage out(w, h);
  for (int y = 0; y < h; ++y) {
    EXPECT_EQ(raw[y * (w * 3 + 1)], 0);
    std::copy_n(&raw[y * (w * 3 + 1) + 1], w * 3, &out.rgb[y * w * 3]);
  }
  return out;
}

TEST(PngWriter, BytesDecodeBackToThePixels) {
  RgbImage img(7, 5);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 37 + 11);
  auto png = encode_png_rgb(img);
  ASSERT_TRUE(png.ok()) << png.status().message();
  const RgbImage back = decode(*png);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgb, img.rgb);
}

TEST(PngWriter, RefusesAnInconsistentImageAndAnUnwritablePath) {
  RgbImage bad(4, 4);
  bad.rgb.pop_back();
  EXPECT_FALSE(encode_png_rgb(bad).ok());
  EXPECT_FALSE(encode_png_rgb(RgbImage()).ok());
  const Status s = write_png_rgb("/nonexistent-dir-for-test/x.png", RgbImage(2, 2));
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent-dir-for-test/x.png"), std::string::npos);
}

TEST(PngWriter, WritesTheFileAtomically) {
  const std::string path = (std::filesystem::temp_directory_path() / "legged_png_writer_test.png").string();
  RgbImage img(3, 2, 200);
  ASSERT_TRUE(write_png_rgb(path, img).ok());
  std::ifstream f(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_EQ(decode(bytes).rgb, img.rgb);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
}

TEST(FrameFigure, YuvToRgbOfGreyAndPrimaries) {
  EXPECT_EQ(yuv_to_rgb(128, 128, 128), (std::array<uint8_t, 3>{128, 128, 128}));
  const auto red = yuv_to_rgb(76, 85, 255);  // BT.601 full-range red
  EXPECT_GE(red[0], 250);
  EXPECT_LE(red[1], 5);
  EXPECT_LE(red[2], 5);
}

TEST(FrameFigure, PanelsShowImageClassesAndRecognisedBoxes) {
  constexpr int w = 8, h = 6, scale = 2;
  std::vector<uint8_t> yuv(w * h * 3, 128);
  std::vector<ColourClass> labels(w * h, ColourClass::kFieldGreen);
  for (int y = 2; y <= 3; ++y) {
    for (int x = 4; x <= 5; ++x) labels[y * w + x] = ColourClass::kOrange;
  }
  Blob ball;
  ball.colour = ColourClass::kOrange;
  ball.x_min_px = 4;
  ball.x_max_px = 5;
  ball.y_min_px = 2;
  ball.y_max_px = 3;
  ball.pixel_count = 4;
  const BlobList blobs = {ball};
  Percepts p;
  p.ball.seen = true;
  p.ball.blob_index = 0;
  FrameFigureInput in{w, h, vision::YuvImageView{yuv.data(), w, h}, vision::LabelImageView{labels.data(), w, h},
                      &blobs, &p};
  const RgbImage fig = frame_figure(in, scale);
  const int panel_w = w * scale, gap = (fig.width - 3 * panel_w) / 2;
  ASSERT_EQ(fig.height, h * scale);
  ASSERT_GT(gap, 0);
  auto px = [&](int panel, int x, int y) {
    const uint8_t* q = &fig.rgb[(static_cast<size_t>(y) * fig.width + panel * (panel_w + gap) + x) * 3];
    return std::array<uint8_t, 3>{q[0], q[1], q[2]};
  };
  EXPECT_EQ(px(0, 0, 0), (std::array<uint8_t, 3>{128, 128, 128}));            // the grey camera image
  EXPECT_EQ(px(1, 0, 0), class_colour(ColourClass::kFieldGreen));             // classes
  EXPECT_EQ(px(1, 4 * scale + 1, 2 * scale + 1), class_colour(ColourClass::kOrange));
  EXPECT_EQ(px(2, 4 * scale, 2 * scale), class_colour(ColourClass::kOrange));  // the ball's box corner
  EXPECT_NE(px(2, 0, 0), class_colour(ColourClass::kFieldGreen));             // darkened elsewhere
  // Without percepts the box is only the grey outline.
  FrameFigureInput plain = in;
  plain.percepts = nullptr;
  EXPECT_EQ(frame_figure(plain, scale).rgb[0], fig.rgb[0]);
  const RgbImage unboxed = frame_figure(plain, scale);
  const uint8_t* corner = &unboxed.rgb[(static_cast<size_t>(2 * scale) * unboxed.width + 2 * (panel_w + gap) + 4 * scale) * 3];
  EXPECT_EQ(corner[0], 128);
}

// --dump: a PNG for each tick divisible by N, named by robot and tick.
TEST(FrameDumper, WritesEveryNthFrame) {
  const std::string dir = (std::filesystem::temp_directory_path() / "legged_frame_dumper_test").string();
  std::filesystem::remove_all(dir);
  FrameDumper dumper(dir, 3, "red-2");
  ASSERT_TRUE(dumper.open().ok());
  const TeamConfig team;
  RobotBrain brain(RobotId{TeamColour::kRed, 2}, team, RobotModel(), FieldModel(), testing::committed_robot_distance(), 1);
  RobotInputs in;
  for (int64_t t = 0; t < 7; ++t) {
    in.tick = t;
    const RobotOutputs out = brain.step(in);
    dumper.after_step(t, 88, 60, in.image, brain, out.trace);
  }
  EXPECT_EQ(dumper.written(), 3);  // ticks 0, 3, 6
  EXPECT_TRUE(std::filesystem::exists(dir + "/red-2-tick000000.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/red-2-tick000003.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/red-2-tick000006.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/red-2-tick000001.png"));
  std::filesystem::remove_all(dir);
}

TEST(FrameDumper, ADirectoryThatCannotBeMadeIsAnError) {
  const std::string file = (std::filesystem::temp_directory_path() / "legged_frame_dumper_file").string();
  { std::ofstream(file) << "x"; }
  FrameDumper dumper(file + "/sub", 1, "red-1");
  const Status s = dumper.open();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("--dump"), std::string::npos);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace legged::robot::figure
