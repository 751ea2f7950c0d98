// Every subcommand loads the configs/ directory through one loader: the
// shipped files load, teams come back in the order asked, and a problem is
// one message naming the command and the option, or the file and the key.
#include "launch/command_configs.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace legged::launch {
namespace {

namespace fs = std::filesystem;
const std::string kConfigs = std::string(LEGGED_SOURCE_DIR) + "/configs";

TEST(CommandConfigs, TheShippedDirectoryLoadsWithTheTeamsInTheOrderAsked) {
  auto c = load_command_configs("match", kConfigs, {{"--home", "cmu"}, {"--away", "unsw"}});
  ASSERT_TRUE(c.ok()) << c.status().message();
  EXPECT_EQ(c->dir, kConfigs);
  EXPECT_DOUBLE_EQ(c->field.def().length_m, 3.0);
  EXPECT_EQ(c->robot.camera.width_px, 88);
  EXPECT_GT(c->rules.half_s, 0.0);
  ASSERT_EQ(c->teams.size(), 2u);
  EXPECT_EQ(c->teams[0].name, "cmu");
  EXPECT_EQ(c->teams[1].name, "unsw");
}

TEST(CommandConfigs, AnUnknownTeamNamesTheCommandAndTheOption) {
  auto c = load_command_configs("match-eval", kConfigs, {{"--home", "unsw"}, {"--away", "nosuch"}});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.status().message().rfind("match-eval: --away: team 'nosuch': unknown team (known: ", 0), 0u)
      << c.status().message();
}

TEST(CommandConfigs, ABadFileNamesTheFileAndTheKey) {
  const fs::path dir = fs::path(testing::TempDir()) / "command_configs_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kConfigs, dir, fs::copy_options::recursive);
  FILE* f = std::fopen((dir / "robot.yaml").string().c_str(), "a");
  ASSERT_NE(f, nullptr);
  std::fputs("no_such_key: 1\n", f);
  std::fclose(f);
  auto c = load_command_configs("walk-eval", dir.string());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("robot.yaml:"), std::string::npos) << c.status().message();
  EXPECT_NE(c.status().message().find("no_such_key: unknown key"), std::string::npos) << c.status().message();
}

}  // namespace
}  // namespace legged::launch
