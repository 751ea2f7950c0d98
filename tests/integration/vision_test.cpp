// Image camera mode end to end with the real processes: a short match in
// image mode (the default) plays and records its camera mode; a robot with
// a broken colour table refuses to start (exit 2); bad vision CLI values are
// bad input; legged view-frame writes a PNG.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using std::chrono::seconds;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("legged_vision_itest_" + name)).string();
}

TEST(Vision, ImageModeMatchPlaysAndRecordsItsCamera) {
  const std::string result = temp_path("match.json");
  const RunResult r =
      run_binary({"legged", "match", "--half", "4", "--seed", "5", "--quiet", "--result", result}, seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(result);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(j.is_discarded());
  EXPECT_EQ(j.value("camera", ""), "image");
  EXPECT_GT(j.value("ticks", 0), 150);
}

TEST(Vision, RobotWithABrokenColourTableRefusesToStart) {
  const std::string table = temp_path("broken.lct");
  { std::ofstream(table) << "not a colour table"; }
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "1", "--colour-table", table}, seconds(30)),
                   "error: --colour-table: ");
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "1", "--colour-table", temp_path("none.lct")},
                              seconds(30)),
                   "error: --colour-table: ");
}

TEST(Vision, BadVisionValuesAreBadInput) {
  expect_bad_input(run_binary({"legged", "match", "--camera", "video"}, seconds(30)), "error: ");
  expect_bad_input(run_binary({"worldsim", "--camera", "video"}, seconds(30)), "error: ");
  expect_bad_input(run_binary({"legged", "vision-eval", "--frames", "0"}, seconds(30)), "error: ");
  expect_bad_input(run_binary({"robot", "--team", "red", "--player", "1", "--dump-every", "0"}, seconds(30)),
                   "error: ");
}

TEST(Vision, ViewFrameWritesAPng) {
  const std::string dir = temp_path("view");
  std::filesystem::remove_all(dir);
  const RunResult r = run_binary({"legged", "view-frame", "--seed", "77", "--frame", "1", "--out", dir}, seconds(60));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = dir + "/view-seed77-frame1.png";
  ASSERT_TRUE(std::filesystem::exists(png)) << r.out;
  std::ifstream f(png, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace legged::itest
