// The team walk section's motion stage and walk profile keys, and the
// robot model's odometry calibration.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "robot/motion/walk_profile.h"

namespace legged {
namespace {

namespace fs = std::filesystem;

// A configs/ tree in the test's temp dir: teams/ and walks/.
fs::path configs_dir() {
  const fs::path dir = fs::path(testing::TempDir()) / "walk_config_test";
  fs::create_directories(dir / "teams");
  fs::create_directories(dir / "walks");
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  FILE* f = std::fopen(p.string().c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs(text.c_str(), f);
  std::fclose(f);
}

const char* kProfile =
    "walk_type: 0\npg: 55\nhf_mm: 75\nhb_mm: 95\nhdf_mm: 17\nhdb_mm: 20\nffo_mm: 35\nfso_mm: 18\nbfo_mm: -30\n"
    "bso_mm: 22\nmax_forward_m_per_step: 0.1\nodometry:\n  forward_gain: 0.9\n  turn_gain: 0.7\n";

TEST(WalkConfig, MotionDefaultsToPWalkAndThinIsAccepted) {
  const fs::path dir = configs_dir();
  write(dir / "teams" / "plain.yaml", "display_name: P\n");
  write(dir / "teams" / "thin.yaml", "display_name: T\nwalk:\n  motion: thin\n");
  auto plain = TeamConfig::load((dir / "teams" / "plain.yaml").string());
  ASSERT_TRUE(plain.ok()) << plain.status().message();
  EXPECT_EQ(plain->walk.motion, WalkMotion::kPWalk);
  EXPECT_FALSE(plain->walk.profile.has_value());
  auto thin = TeamConfig::load((dir / "teams" / "thin.yaml").string());
  ASSERT_TRUE(thin.ok()) << thin.status().message();
  EXPECT_EQ(thin->walk.motion, WalkMotion::kThin);
}

TEST(WalkConfig, UnknownMotionIsAnErrorNamingTheKey) {
  const fs::path dir = configs_dir();
  write(dir / "teams" / "bad.yaml", "display_name: B\nwalk:\n  motion: hop\n");
  auto team = TeamConfig::load((dir / "teams" / "bad.yaml").string());
  ASSERT_FALSE(team.ok());
  EXPECT_NE(team.status().message().find("walk.motion"), std::string::npos) << team.status().message();
  EXPECT_NE(team.status().message().find("hop"), std::string::npos);
}

TEST(WalkConfig, ProfileByNameOrFileSetsWalkTypePgStanceAndCalibration) {
  const fs::path dir = configs_dir();
  write(dir / "walks" / "quick.yaml", kProfile);
  write(dir / "teams" / "named.yaml", "display_name: N\nwalk:\n  walk_type: 1\n  pg: 80\n  profile: quick\n");
  write(dir / "teams" / "filed.yaml", "display_name: F\nwalk:\n  profile: ../walks/quick.yaml\n"
                                      "  max_forward_m_per_step: 0.08\n");
  auto named = TeamConfig::load((dir / "teams" / "named.yaml").string());
  ASSERT_TRUE(named.ok()) << named.status().message();
  ASSERT_TRUE(named->walk.profile.has_value());
  EXPECT_EQ(named->walk.profile->name, "quick");
  EXPECT_EQ(named->walk.walk_type, WalkType::kFastTrot);  // the profile's, not the team's
  EXPECT_EQ(named->walk.pg, 55);
  EXPECT_DOUBLE_EQ(named->walk.max_forward_m_per_step, 0.1);
  EXPECT_DOUBLE_EQ(named->walk.profile->hf_mm, 75.0);
  ASSERT_TRUE(named->walk.profile->odometry.has_value());
  EXPECT_DOUBLE_EQ(named->walk.profile->odometry->turn_gain, 0.7);
  EXPECT_DOUBLE_EQ(named->walk.profile->odometry->left_gain, 1.0);
  auto filed = TeamConfig::load((dir / "teams" / "filed.yaml").string());
  ASSERT_TRUE(filed.ok()) << filed.status().message();
  EXPECT_EQ(filed->walk.pg, 55);
  EXPECT_DOUBLE_EQ(filed->walk.max_forward_m_per_step, 0.08);  // the team's own wins
}

TEST(WalkConfig, MissingOrBadProfileIsAnErrorNamingTheKey) {
  const fs::path dir = configs_dir();
  write(dir / "walks" / "broken.yaml", "walk_type: 0\npg: 63\n");
  write(dir / "teams" / "missing.yaml", "display_name: M\nwalk:\n  profile: nosuchwalk\n");
  write(dir / "teams" / "broken.yaml", "display_name: B\nwalk:\n  profile: broken\n");
  auto missing = TeamConfig::load((dir / "teams" / "missing.yaml").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("walk.profile"), std::string::npos) << missing.status().message();
  auto broken = TeamConfig::load((dir / "teams" / "broken.yaml").string());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("walk.profile"), std::string::npos) << broken.status().message();
}

TEST(WalkConfig, ProfileYamlReadsBackTheSameValues) {
  const fs::path dir = configs_dir();
  write(dir / "walks" / "quick.yaml", kProfile);
  auto a = WalkProfile::load((dir / "walks" / "quick.yaml").string());
  ASSERT_TRUE(a.ok()) << a.status().message();
  write(dir / "walks" / "again.yaml", walk_profile_yaml(*a, "written by the test\nsecond line"));
  auto b = WalkProfile::load((dir / "walks" / "again.yaml").string());
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ(b->pg, a->pg);
  EXPECT_DOUBLE_EQ(b->bfo_mm, a->bfo_mm);
  EXPECT_DOUBLE_EQ(*b->max_forward_m_per_step, *a->max_forward_m_per_step);
  EXPECT_DOUBLE_EQ(b->odometry->forward_gain, 0.9);
}

TEST(WalkConfig, RobotModelReadsOdometryCalibrationPerWalkType) {
  const fs::path dir = configs_dir();
  write(dir / "robot_cal.yaml", "odometry_calibration:\n  trot:\n    turn_gain: 0.66\n    forward_offset_cm: 0.2\n");
  auto r = RobotModel::load((dir / "robot_cal.yaml").string());
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_DOUBLE_EQ(r->odometry_calibration[1].turn_gain, 0.66);
  EXPECT_DOUBLE_EQ(r->odometry_calibration[1].forward_offset_cm, 0.2);
  EXPECT_DOUBLE_EQ(r->odometry_calibration[0].turn_gain, 1.0);
  write(dir / "robot_bad.yaml", "odometry_calibration:\n  trot:\n    turn_gain: 9\n");
  auto bad = RobotModel::load((dir / "robot_bad.yaml").string());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("odometry_calibration.trot.turn_gain"), std::string::npos)
      << bad.status().message();
}

}  // namespace
}  // namespace legged
