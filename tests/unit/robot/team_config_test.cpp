// A team config is a composition of its modules' definitions: the shipped
// teams load, each section reaches its definition, and a key the team's
// behaviour does not read is an error naming it.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/config/config_paths.h"
#include "robot/core/team_config.h"

namespace legged {
namespace {

const std::string kConfigs = std::string(LEGGED_SOURCE_DIR) + "/configs";

// Writes `text` as a team file in the test's temp dir and loads it.
Expected<TeamConfig> load_text(const std::string& stem, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + stem + ".yaml";
  FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return TeamConfig::load(path);
}

TEST(TeamConfig, EveryShippedTeamLoads) {
  const auto names = known_team_names(kConfigs);
  ASSERT_GE(names.size(), 13u);
  for (const auto& n : names) {
    auto path = team_config_path(kConfigs, n);
    ASSERT_TRUE(path.ok()) << path.status().message();
    auto team = TeamConfig::load(*path);
    EXPECT_TRUE(team.ok()) << team.status().message();
    if (team.ok()) {
      EXPECT_EQ(team->name, n);
    }
  }
}

TEST(TeamConfig, EachSectionReachesItsDefinition) {
  auto t = load_text("team_sections",
                     "display_name: Sections\n"
                     "walk:\n  walk_type: 0\n  pg: 70\n  max_turn_deg_per_step: 20\n"
                     "localisation:\n  method: mcl\n  mcl_particles: 123\n  seed_improvements: false\n"
                     "teamcomm:\n  send_every_ticks: 7\n  stale_after_ticks: 40\n"
                     "reaction:\n  delay_ticks: 12\n"
                     "behaviour:\n  kind: seed\n  kick_range_m: 0.6\n  call_ball: false\n");
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(t->display_name, "Sections");
  EXPECT_EQ(t->walk.walk_type, WalkType::kFastTrot);
  EXPECT_EQ(t->walk.pg, 70);
  EXPECT_NEAR(t->walk.max_turn_rad_per_step, 20.0 * 3.14159265358979323846 / 180.0, 1e-12);
  EXPECT_EQ(t->localisation.method, LocalisationMethod::kMcl);
  EXPECT_EQ(t->localisation.mcl_particles, 123);
  EXPECT_FALSE(t->localisation.seed_improvements);
  EXPECT_EQ(t->teamcomm.send_every_ticks, 7);
  EXPECT_EQ(t->teamcomm.stale_after_ticks, 40);
  EXPECT_EQ(t->reaction.delay_ticks, 12);
  EXPECT_EQ(t->behaviour.kind, BehaviourKind::kSeed);
  EXPECT_DOUBLE_EQ(t->behaviour.kick_range_m, 0.6);
  EXPECT_FALSE(t->behaviour.call_ball);
}

TEST(TeamConfig, AbsentSectionsKeepTheDefinitionsDefaults) {
  auto t = load_text("team_defaults", "display_name: Defaults\n");
  ASSERT_TRUE(t.ok()) << t.status().message();
  const TeamConfig defaults;
  EXPECT_EQ(t->walk.pg, defaults.walk.pg);
  EXPECT_EQ(t->behaviour.kind, BehaviourKind::kSimple);
  EXPECT_DOUBLE_EQ(t->simple.aligned_rad, defaults.simple.aligned_rad);
  EXPECT_EQ(t->localisation.method, LocalisationMethod::kDeadReckoning);
  EXPECT_EQ(t->teamcomm.send_every_ticks, defaults.teamcomm.send_every_ticks);
  EXPECT_EQ(t->reaction.delay_ticks, 0);
}

TEST(TeamConfig, SimpleBehaviourKeysInASeedTeamAreAnErrorNamingTheKey) {
  auto t = load_text("team_dead_simple",
                     "display_name: Dead\nbehaviour:\n  kind: seed\nsimple_behaviour:\n  aligned_rad: 0.5\n");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("team_dead_simple.yaml:5: simple_behaviour.aligned_rad: read only by the "
                                      "simple behaviour (behaviour.kind is seed)"),
            std::string::npos)
      << t.status().message();
}

TEST(TeamConfig, SeedParametersInASimpleTeamAreAnErrorNamingTheKey) {
  auto t = load_text("team_dead_seed", "display_name: Dead\nbehaviour:\n  kind: simple\n  kick_range_m: 0.5\n");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("behaviour.kick_range_m: read only by the seed behaviour (kind is simple)"),
            std::string::npos)
      << t.status().message();
  // No kind at all is the simple baseline too.
  auto bare = load_text("team_dead_seed_bare", "display_name: Dead\nbehaviour:\n  call_ball: false\n");
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.status().message().find("behaviour.call_ball: read only by the seed behaviour"), std::string::npos);
}

TEST(TeamConfig, TheReactionDelayIsNoLongerASimpleBehaviourKey) {
  auto t = load_text("team_old_reaction",
                     "display_name: Old\nbehaviour:\n  kind: simple\nsimple_behaviour:\n  reaction_ticks: 4\n");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("simple_behaviour.reaction_ticks: unknown key"), std::string::npos)
      << t.status().message();
  auto bad = load_text("team_bad_reaction", "display_name: Bad\nreaction:\n  delay_ticks: 300\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("reaction.delay_ticks: 300 is out of range [0, 250]"), std::string::npos)
      << bad.status().message();
}

TEST(TeamConfig, PgMustBeAMultipleOfFive) {
  auto team = load_text("team_pg", "display_name: T\nwalk:\n  pg: 63\n");
  ASSERT_FALSE(team.ok());
  EXPECT_NE(team.status().message().find("walk.pg: must be a positive multiple of 5"), std::string::npos);
}

}  // namespace
}  // namespace legged
