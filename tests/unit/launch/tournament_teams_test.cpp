// Every team of the RoboCup 2000 tournament has a team config the loader
// accepts, and the configs keep the seed's ordering of speed (chapter 10).
#include <gtest/gtest.h>

#include <string>

#include "common/config/config_paths.h"
#include "robot/core/team_config.h"
#include "referee/tournament/tournament_def.h"

namespace legged {
namespace {

namespace tour = referee::tournament;

std::string configs() { return config_dir(); }

TEST(TournamentTeams, EveryRoboCup2000TeamHasALoadableConfig) {
  auto def = tour::load_tournament(configs() + "/tournaments/robocup2000.yaml");
  ASSERT_TRUE(def) << def.status().message();
  ASSERT_EQ(def->teams.size(), static_cast<size_t>(tour::kTeamCount));
  for (const std::string& name : def->teams) {
    auto path = team_config_path(configs(), name);
    ASSERT_TRUE(path) << name << ": " << path.status().message();
    auto team = TeamConfig::load(*path);
    ASSERT_TRUE(team) << name << ": " << team.status().message();
    EXPECT_EQ(team->name, name);
    EXPECT_FALSE(team->display_name.empty()) << name;
  }
}

double forward_mps(const std::string& name) {
  auto team = TeamConfig::load(*team_config_path(configs(), name));
  return team->walk.max_forward_m_per_step / team->walk.step_period_s();
}

TEST(TournamentTeams, UnswWalksFastestAndTheCrawlGaitsAreSlower) {
  auto def = tour::load_tournament(configs() + "/tournaments/robocup2000.yaml");
  ASSERT_TRUE(def);
  for (const std::string& name : def->teams) {
    if (name != "unsw") {
      EXPECT_LT(forward_mps(name), forward_mps("unsw")) << name;
    }
  }
  EXPECT_LT(forward_mps("cmu"), 0.75 * forward_mps("unsw"));
  EXPECT_LT(forward_mps("lrp"), 0.75 * forward_mps("unsw"));
}

TEST(TournamentTeams, McGillReactsThreeToFourSecondsLate) {
  auto team = TeamConfig::load(*team_config_path(configs(), "mcgill"));
  ASSERT_TRUE(team);
  EXPECT_GE(team->reaction.delay_ticks, 75);
  EXPECT_LE(team->reaction.delay_ticks, 100);
}

}  // namespace
}  // namespace legged
