// ParaWalkParams defaults, factories and validate().
#include "robot/motion/pwalk/para_walk_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace legged::robot::pwalk {
namespace {

TEST(ParaWalkParams, FastTrotDefaultsAreTheAppendixTable) {
  const ParaWalkParams p = default_params(WalkType::kFastTrot);
  EXPECT_EQ(p.walk_type, WalkType::kFastTrot);
  EXPECT_EQ(p.pg, 65);
  EXPECT_EQ(p.hf_mm, 73);
  EXPECT_EQ(p.hb_mm, 97);
  EXPECT_EQ(p.hdf_mm, 16);
  EXPECT_EQ(p.hdb_mm, 19);
  EXPECT_EQ(p.ffo_mm, 33);
  EXPECT_EQ(p.fso_mm, 20);
  EXPECT_EQ(p.bfo_mm, -35);
  EXPECT_EQ(p.bso_mm, 20);
}

TEST(ParaWalkParams, TrotDefaultsAreTheAppendixTable) {
  const ParaWalkParams p = default_params(WalkType::kTrot);
  EXPECT_EQ(p.walk_type, WalkType::kTrot);
  EXPECT_EQ(p.pg, 80);
  EXPECT_EQ(p.hf_mm, 100);
  EXPECT_EQ(p.hb_mm, 120);
  EXPECT_EQ(p.hdf_mm, 15);
  EXPECT_EQ(p.hdb_mm, 18);
  EXPECT_EQ(p.ffo_mm, 25);
  EXPECT_EQ(p.fso_mm, 20);
  EXPECT_EQ(p.bfo_mm, -25);
  EXPECT_EQ(p.bso_mm, 20);
}

TEST(ParaWalkParams, SimpleWalkFactoryUsesTrotDefaultsAndNoHead) {
  const ParaWalkParams p = make_para_walk(4.0, -1.5, 10.0);
  EXPECT_EQ(p.walk_type, WalkType::kTrot);
  EXPECT_EQ(p.forward_cm, 4.0);
  EXPECT_EQ(p.left_cm, -1.5);
  EXPECT_EQ(p.turn_ccw_deg, 10.0);
  EXPECT_EQ(p.pg, 80);
  EXPECT_EQ(p.head_type, kHeadNone);
}

TEST(ParaWalkParams, HeadFactoryIsHeadOnly) {
  const ParaWalkParams p = make_para_head(kHeadRelative, 5.0, -7.0);
  EXPECT_EQ(p.walk_type, WalkType::kHeadOnly);
  EXPECT_EQ(p.head_type, kHeadRelative);
  EXPECT_EQ(p.tilt_deg, 5.0);
  EXPECT_EQ(p.pan_deg, -7.0);
  EXPECT_TRUE(validate(p).ok());
}

TEST(ParaWalkParams, TwelveArgumentFormTakesPgFromTheWalkTypeTable) {
  const ParaWalkParams p = make_para_walk(WalkType::kFastTrot, 4, 0, 0, 70, 95, 14, 17, 30, 18, -30, 22);
  EXPECT_EQ(p.pg, 65);
  EXPECT_EQ(p.hf_mm, 70);
  EXPECT_EQ(p.hb_mm, 95);
  EXPECT_EQ(p.hdf_mm, 14);
  EXPECT_EQ(p.hdb_mm, 17);
  EXPECT_EQ(p.ffo_mm, 30);
  EXPECT_EQ(p.fso_mm, 18);
  EXPECT_EQ(p.bfo_mm, -30);
  EXPECT_EQ(p.bso_mm, 22);
  EXPECT_EQ(p.head_type, kHeadNone);
}

TEST(ParaWalkParams, FullFormMatchesTheSeedExampleCall) {
  // makeParaWalk(0,4,0,0,65,73,97,16,19,33,20,-35,20,1,1,2,0), seed chapter 6.
  const ParaWalkParams p = make_para_walk(WalkType::kFastTrot, 4, 0, 0, 65, 73, 97, 16, 19, 33, 20, -35, 20, 1, 1, 2, 0);
  ParaWalkParams expected = default_params(WalkType::kFastTrot);
  expected.forward_cm = 4;
  expected.head_type = kHeadRelative;
  expected.tilt_deg = 1;
  expected.pan_deg = 2;
  EXPECT_EQ(p.pg, expected.pg);
  EXPECT_EQ(p.hf_mm, expected.hf_mm);
  EXPECT_EQ(p.bfo_mm, expected.bfo_mm);
  EXPECT_EQ(p.forward_cm, 4);
  EXPECT_EQ(p.head_type, 1);
  EXPECT_EQ(p.tilt_deg, 1);
  EXPECT_EQ(p.pan_deg, 2);
  EXPECT_TRUE(validate(p).ok());
}

TEST(ParaWalkValidate, AcceptsEveryWalkTypesDefaults) {
  for (WalkType type : {WalkType::kFastTrot, WalkType::kTrot, WalkType::kKick, WalkType::kHeadOnly}) {
    EXPECT_TRUE(validate(default_params(type)).ok()) << walk_type_name(type) << ": " << validate(default_params(type)).message();
  }
}

TEST(ParaWalkValidate, AcceptsAKickWithAllOtherParametersZero) {
  ParaWalkParams p = make_para_walk(WalkType::kKick, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
  EXPECT_TRUE(validate(p).ok()) << validate(p).message();
}

struct BadCase {
  std::string field;
  std::function<void(ParaWalkParams&)> spoil;
};

void expect_refused_naming(const ParaWalkParams& base, const std::vector<BadCase>& cases) {
  for (const BadCase& c : cases) {
    ParaWalkParams p = base;
    c.spoil(p);
    const Status s = validate(p);
    EXPECT_FALSE(s.ok()) << c.field;
    EXPECT_EQ(s.message().rfind(c.field + ": ", 0), 0u) << "message '" << s.message() << "' should name " << c.field;
  }
}

TEST(ParaWalkValidate, RefusesEachBadParameterNamingIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect_refused_naming(default_params(WalkType::kTrot), {
                                                   {"walk_type", [](ParaWalkParams& p) { p.walk_type = static_cast<WalkType>(3); }},
                                                   {"forward_cm", [&](ParaWalkParams& p) { p.forward_cm = nan; }},
                                                   {"forward_cm", [](ParaWalkParams& p) { p.forward_cm = 25; }},
                                                   {"left_cm", [&](ParaWalkParams& p) { p.left_cm = inf; }},
                                                   {"turn_ccw_deg", [&](ParaWalkParams& p) { p.turn_ccw_deg = -inf; }},
                                                   {"turn_ccw_deg", [](ParaWalkParams& p) { p.turn_ccw_deg = 90; }},
                                                   {"pg", [](ParaWalkParams& p) { p.pg = 63; }},
                                                   {"pg", [](ParaWalkParams& p) { p.pg = 0; }},
                                                   {"pg", [](ParaWalkParams& p) { p.pg = -5; }},
                                                   {"hf_mm", [](ParaWalkParams& p) { p.hf_mm = 200; }},
                                                   {"hf_mm", [&](ParaWalkParams& p) { p.hf_mm = nan; }},
                                                   {"hb_mm", [](ParaWalkParams& p) { p.hb_mm = 10; }},
                                                   {"hdf_mm", [](ParaWalkParams& p) { p.hdf_mm = 0; }},
                                                   {"hdf_mm", [](ParaWalkParams& p) { p.hdf_mm = -3; }},
                                                   {"hdb_mm", [](ParaWalkParams& p) { p.hdb_mm = 0; }},
                                                   {"hdb_mm", [&](ParaWalkParams& p) { p.hdb_mm = nan; }},
                                                   {"ffo_mm", [](ParaWalkParams& p) { p.ffo_mm = 120; }},
                                                   {"fso_mm", [](ParaWalkParams& p) { p.fso_mm = -50; }},
                                                   {"bfo_mm", [](ParaWalkParams& p) { p.bfo_mm = -100; }},
                                                   {"bso_mm", [&](ParaWalkParams& p) { p.bso_mm = inf; }},
                                                   {"head_type", [](ParaWalkParams& p) { p.head_type = 4; }},
                                                   {"head_type", [](ParaWalkParams& p) { p.head_type = -1; }},
                                                   {"tilt_deg", [&](ParaWalkParams& p) { p.tilt_deg = nan; }},
                                                   {"pan_deg", [&](ParaWalkParams& p) { p.pan_deg = inf; }},
                                                   {"mouth_deg", [&](ParaWalkParams& p) { p.mouth_deg = nan; }},
                                               });
}

TEST(ParaWalkValidate, RefusesNonFiniteLegFieldsEvenWhereTheyHaveNoEffect) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused_naming(default_params(WalkType::kKick), {{"hf_mm", [&](ParaWalkParams& p) { p.hf_mm = nan; }},
                                                {"forward_cm", [&](ParaWalkParams& p) { p.forward_cm = nan; }}});
  expect_refused_naming(make_para_head(kHeadAbsolute, 0, 0),
                        {{"bso_mm", [&](ParaWalkParams& p) { p.bso_mm = nan; }},
                         {"tilt_deg", [&](ParaWalkParams& p) { p.tilt_deg = nan; }}});
}

TEST(ParaWalkValidate, PgMessageSaysWhatIsWrong) {
  ParaWalkParams p = default_params(WalkType::kFastTrot);
  p.pg = 63;
  EXPECT_EQ(validate(p).message(), "pg: 63 is not a positive multiple of 5");
}

}  // namespace
}  // namespace legged::robot::pwalk
