// The robot distance curve's data file (robot/perception/robots/
// robot_distance_file.h): the committed configs/vision/robot_distance.yaml
// holds exactly the curve the robot has always been fitted to (so matches
// do not change), what is written reads back bit for bit, and a missing or
// malformed file is an error naming the file and what is wrong.
#include "robot/perception/robots/robot_distance_file.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

#include "common/config/config_paths.h"

namespace legged::robot {
namespace {

uint64_t bits(double v) {
  uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void expect_same_bits(const RobotDistanceFit& got, const RobotDistanceFit& want) {
  EXPECT_EQ(bits(got.a_m), bits(want.a_m)) << got.a_m << " vs " << want.a_m;
  EXPECT_EQ(bits(got.b_px), bits(want.b_px)) << got.b_px << " vs " << want.b_px;
  EXPECT_EQ(bits(got.c), bits(want.c)) << got.c << " vs " << want.c;
}

std::string error_of(const std::string& text) {
  auto fit = parse_robot_distance(text, "curve.yaml");
  EXPECT_FALSE(fit.ok()) << text;
  return fit.ok() ? std::string() : fit.status().message();
}

TEST(RobotDistanceFile, TheCommittedCurveIsTheOneTheRobotPlaysWith) {
  // The curve robot_distance_fit makes with the default colour table (seed
  // 4300, 636 of 1500 samples): the image matches' truth hashes in the docs
  // were recorded with it.
  const RobotDistanceFit want{0.019520764982434068, 22916.632156608892, 2.2389256524999999};
  auto fit = load_robot_distance(robot_distance_path(config_dir()));
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  expect_same_bits(*fit, want);
}

TEST(RobotDistanceFile, ThePathIsInTheConfigsVisionFolder) {
  EXPECT_EQ(robot_distance_path("/x/configs"), "/x/configs/vision/robot_distance.yaml");
}

TEST(RobotDistanceFile, WhatIsWrittenReadsBackBitForBit) {
  for (const RobotDistanceFit& f : {RobotDistanceFit{0.1, 1000.0, 1.0}, RobotDistanceFit{0.1 + 0.2, 1.0 / 3.0 + 1, 2.0 / 3.0},
                                    RobotDistanceFit{1e-9, 1e12, 10.0}, RobotDistanceFit{0.020586436291640441,
                                                                                          22223.675407271068, 0.01}}) {
    const std::string text = robot_distance_yaml(f, "made by hand\n\nfor a test");
    EXPECT_EQ(text.rfind("# made by hand\n#\n# for a test\na_m: ", 0), 0u) << text;
    auto back = parse_robot_distance(text, "round.yaml");
    ASSERT_TRUE(back.ok()) << back.status().message();
    expect_same_bits(*back, f);
  }
}

TEST(RobotDistanceFile, AMissingFileSaysWhereAndHowToGetOne) {
  auto fit = load_robot_distance("/nonexistent/configs/vision/robot_distance.yaml");
  ASSERT_FALSE(fit.ok());
  const std::string& m = fit.status().message();
  EXPECT_EQ(m.rfind("/nonexistent/configs/vision/robot_distance.yaml: no such robot distance curve", 0), 0u) << m;
  EXPECT_NE(m.find("robot_distance_fit"), std::string::npos) << m;
}

TEST(RobotDistanceFile, BadValuesNameTheFileTheLineAndTheKey) {
  EXPECT_EQ(error_of("a_m: 0.02\nb_px: 20000\n"), "curve.yaml:1: c: missing required key");
  EXPECT_EQ(error_of("a_m: 0.02\nb_px: 20000\nc: -1\n"), "curve.yaml:3: c: -1 is out of range [0.01, 10]");
  EXPECT_EQ(error_of("a_m: 0\nb_px: 20000\nc: 2\n"), "curve.yaml:1: a_m: 0 is out of range [1e-09, 100]");
  EXPECT_EQ(error_of("a_m: 0.02\nb_px: lots\nc: 2\n"), "curve.yaml:2: b_px: expected a number, got 'lots'");
  EXPECT_EQ(error_of("a_m: .nan\nb_px: 20000\nc: 2\n"), "curve.yaml:1: a_m: must be a finite number");
  EXPECT_EQ(error_of("a_m: 0.02\nb_px: 20000\nc: 2\nd: 1\n"), "curve.yaml:4: d: unknown key (did you mean 'c'?)");
  EXPECT_EQ(error_of("a_m: [0.02\n").rfind("curve.yaml:", 0), 0u);
  EXPECT_NE(error_of("a_m: [0.02\n").find("YAML syntax error"), std::string::npos);
  EXPECT_EQ(error_of(""), "curve.yaml:1: a_m: missing required key");
}

}  // namespace
}  // namespace legged::robot
