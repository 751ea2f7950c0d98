// How every evaluation tool judges its targets (launch/eval/target_sheet.h).
#include "launch/eval/target_sheet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace legged::launch {
namespace {

Target make(std::optional<double> value, TargetBound bound, double limit, double tolerance = 0.0) {
  return Target{"figure", value, bound, limit, tolerance, TargetUnit::kFraction, ""};
}

TEST(TargetSheet, EachBoundJudgesItsSideOfTheLimit) {
  EXPECT_TRUE(make(0.95, TargetBound::kAtLeast, 0.95).met());
  EXPECT_FALSE(make(0.9499, TargetBound::kAtLeast, 0.95).met());
  EXPECT_TRUE(make(0.01, TargetBound::kAtMost, 0.01).met());
  EXPECT_FALSE(make(0.0101, TargetBound::kAtMost, 0.01).met());
  EXPECT_FALSE(make(10.0, TargetBound::kBelow, 10.0).met());
  EXPECT_TRUE(make(9.99, TargetBound::kBelow, 10.0).met());
  EXPECT_TRUE(make(1380.0, TargetBound::kWithin, 1200.0, 0.15).met());
  EXPECT_FALSE(make(1381.0, TargetBound::kWithin, 1200.0, 0.15).met());
  EXPECT_TRUE(make(1020.0, TargetBound::kWithin, 1200.0, 0.15).met());
  EXPECT_FALSE(make(1019.0, TargetBound::kWithin, 1200.0, 0.15).met());
}

TEST(TargetSheet, AFigureNotMeasuredIsMissedNeverMet) {
  EXPECT_FALSE(make(std::nullopt, TargetBound::kAtMost, 1.0).met());
  EXPECT_FALSE(make(std::nan(""), TargetBound::kAtMost, 1.0).met());
}

TEST(TargetSheet, TheExitCodeFailsOnAnyMissUnlessNotJudging) {
  TargetSheet sheet;
  EXPECT_EQ(sheet.exit_code(true), 0);  // nothing stated, nothing missed
  sheet.add(make(0.99, TargetBound::kAtLeast, 0.97));
  EXPECT_TRUE(sheet.all_met());
  EXPECT_EQ(sheet.exit_code(true), 0);
  sheet.add(make(0.5, TargetBound::kAtLeast, 0.97));
  EXPECT_FALSE(sheet.all_met());
  EXPECT_EQ(sheet.exit_code(true), 1);
  EXPECT_EQ(sheet.exit_code(false), 0);  // --no-targets
}

TEST(TargetSheet, JsonAndTextSayTheVerdict) {
  TargetSheet sheet;
  sheet.add({"ball_recall", 0.5, TargetBound::kAtLeast, 0.95, 0.0, TargetUnit::kFraction, ""});
  sheet.add({"speed", 1200.0, TargetBound::kWithin, 1200.0, 0.15, TargetUnit::kCmPerMinute, "note"});
  sheet.add({"recovery", std::nullopt, TargetBound::kBelow, 5.0, 0.0, TargetUnit::kSeconds, ""});
  const nlohmann::json j = sheet.json();
  EXPECT_EQ(j["ball_recall"]["met"], false);
  EXPECT_EQ(j["ball_recall"]["bound"], ">=");
  EXPECT_EQ(j["speed"]["met"], true);
  EXPECT_EQ(j["speed"]["tolerance_fraction"], 0.15);
  EXPECT_TRUE(j["recovery"]["value"].is_null());
  EXPECT_EQ(j["recovery"]["met"], false);

  char* text = nullptr;
  size_t size = 0;
  std::FILE* out = open_memstream(&text, &size);
  sheet.print(out);
  std::fclose(out);
  const std::string printed(text, size);
  std::free(text);
  EXPECT_NE(printed.find("ball_recall"), std::string::npos);
  EXPECT_NE(printed.find("50.0 %"), std::string::npos);
  EXPECT_NE(printed.find("NOT MET"), std::string::npos);
  EXPECT_NE(printed.find("not measured"), std::string::npos);
  EXPECT_NE(printed.find("1200 cm/min"), std::string::npos);
}

}  // namespace
}  // namespace legged::launch
