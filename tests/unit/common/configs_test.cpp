// The shipped configs load, and the loaders refuse bad values.
#include <gtest/gtest.h>

#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/config/team_config.h"
#include "common/field/field_model.h"

namespace legged {
namespace {

const std::string kConfigs = std::string(LEGGED_SOURCE_DIR) + "/configs";

TEST(ShippedConfigs, FieldRobotAndTeamsLoad) {
  auto field = FieldModel::load(kConfigs + "/field.yaml");
  ASSERT_TRUE(field.ok()) << field.status().message();
  EXPECT_DOUBLE_EQ(field->def().length_m, 3.0);
  auto robot = RobotModel::load(kConfigs + "/robot.yaml");
  ASSERT_TRUE(robot.ok()) << robot.status().message();
  EXPECT_EQ(robot->camera.width_px, 88);
  EXPECT_NEAR(rad_to_deg(robot->camera.hfov_rad), 57.6, 1e-9);
  const auto names = known_team_names(kConfigs);
  ASSERT_GE(names.size(), 2u);
  for (const auto& n : names) {
    auto path = team_config_path(kConfigs, n);
    ASSERT_TRUE(path.ok());
    auto team = TeamConfig::load(*path);
    EXPECT_TRUE(team.ok()) << team.status().message();
  }
}

TEST(ShippedConfigs, UnknownTeamNamesTheKnownOnes) {
  auto path = team_config_path(kConfigs, "nosuchteam");
  ASSERT_FALSE(path.ok());
  EXPECT_NE(path.status().message().find("unknown team"), std::string::npos);
  EXPECT_NE(path.status().message().find("unsw"), std::string::npos);
  EXPECT_FALSE(team_config_path(kConfigs, "../field").ok());
}

TEST(TeamConfig, PgMustBeAMultipleOfFive) {
  const std::string path = testing::TempDir() + "/team_pg.yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("display_name: T\nwalk:\n  pg: 63\n", f);
  std::fclose(f);
  auto team = TeamConfig::load(path);
  ASSERT_FALSE(team.ok());
  EXPECT_NE(team.status().message().find("walk.pg: must be a positive multiple of 5"), std::string::npos);
}

}  // namespace
}  // namespace legged
