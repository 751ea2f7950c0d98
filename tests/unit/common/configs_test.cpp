// The shipped field and robot configs load; team names resolve to files.
#include <gtest/gtest.h>

#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/field/field_model.h"

namespace legged {
namespace {

const std::string kConfigs = std::string(LEGGED_SOURCE_DIR) + "/configs";

TEST(ShippedConfigs, FieldAndRobotLoad) {
  auto field = FieldModel::load(kConfigs + "/field.yaml");
  ASSERT_TRUE(field.ok()) << field.status().message();
  EXPECT_DOUBLE_EQ(field->def().length_m, 3.0);
  auto robot = RobotModel::load(kConfigs + "/robot.yaml");
  ASSERT_TRUE(robot.ok()) << robot.status().message();
  EXPECT_EQ(robot->camera.width_px, 88);
  EXPECT_NEAR(rad_to_deg(robot->camera.hfov_rad), 57.6, 1e-9);
}

TEST(ShippedConfigs, UnknownTeamNamesTheKnownOnes) {
  auto path = team_config_path(kConfigs, "nosuchteam");
  ASSERT_FALSE(path.ok());
  EXPECT_NE(path.status().message().find("unknown team"), std::string::npos);
  EXPECT_NE(path.status().message().find("unsw"), std::string::npos);
  EXPECT_FALSE(team_config_path(kConfigs, "../field").ok());
}

}  // namespace
}  // namespace legged
