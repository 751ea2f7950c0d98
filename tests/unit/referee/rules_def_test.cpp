// RulesDef::load/parse: the strict reader's errors name file:line:key.
#include <gtest/gtest.h>

#include <string>

#include "referee/rules/referee_core.h"

namespace legged::referee {
namespace {

TEST(RulesDef, ShippedRobocup2000RulesLoadWithTenMinuteHalves) {
  auto r = RulesDef::load(std::string(LEGGED_SOURCE_DIR) + "/configs/rules/robocup2000.yaml");
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r->half_s, 600.0);
  EXPECT_EQ(ticks_for_s(r->half_s), 15000);
  EXPECT_TRUE(r->switch_ends_at_half);
  EXPECT_TRUE(r->auto_start);
  EXPECT_GE(r->inactive_after_ticks, 1);
}

TEST(RulesDef, UnknownKeyIsAnErrorNamingFileLineAndKey) {
  auto r = RulesDef::parse("half_s: 600\nredy_s: 2\n", "rules.yaml");
  ASSERT_FALSE(r.ok());
  const std::string& m = r.status().message();
  EXPECT_NE(m.find("rules.yaml:2:"), std::string::npos) << m;
  EXPECT_NE(m.find("redy_s"), std::string::npos) << m;
}

TEST(RulesDef, ZeroHalfIsRejected) {
  auto r = RulesDef::parse("ready_s: 1\nhalf_s: 0\n", "rules.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("rules.yaml:2: half_s"), std::string::npos) << r.status().message();
}

TEST(RulesDef, NegativeHalfIsRejected) {
  auto r = RulesDef::parse("half_s: -10\n", "rules.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("rules.yaml:1: half_s"), std::string::npos) << r.status().message();
}

TEST(RulesDef, MissingHalfIsRejected) {
  auto r = RulesDef::parse("ready_s: 1\n", "rules.yaml");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("half_s"), std::string::npos) << r.status().message();
}

TEST(RulesDef, NegativeDurationAndZeroInactiveAreRejected) {
  EXPECT_FALSE(RulesDef::parse("half_s: 60\nset_s: -1\n", "r.yaml").ok());
  EXPECT_FALSE(RulesDef::parse("half_s: 60\ninactive_after_ticks: 0\n", "r.yaml").ok());
  EXPECT_FALSE(RulesDef::parse("half_s: 60\nswitch_ends_at_half: maybe\n", "r.yaml").ok());
}

TEST(RulesDef, AbsentKeysKeepTheDefaults) {
  auto r = RulesDef::parse("half_s: 120\n", "r.yaml");
  ASSERT_TRUE(r.ok()) << r.status().message();
  const RulesDef d;
  EXPECT_EQ(r->half_s, 120.0);
  EXPECT_EQ(r->ready_s, d.ready_s);
  EXPECT_EQ(r->inactive_after_ticks, d.inactive_after_ticks);
}

TEST(RulesDef, DurationsRoundToWholeTicks) {
  EXPECT_EQ(ticks_for_s(2.0), 50);
  EXPECT_EQ(ticks_for_s(0.999), 25);
  EXPECT_EQ(ticks_for_s(0.0), 0);
  EXPECT_EQ(ticks_for_s(-3.0), 0);
}

}  // namespace
}  // namespace legged::referee
