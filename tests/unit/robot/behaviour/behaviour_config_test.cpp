// The team configs' behaviour sections (configs/teams/*.yaml): every team
// loads, the RoboCup 2000 teams play the seed's roles, the baseline plays
// the simple behaviour, and bad values are load errors naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "robot/core/team_config.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour.h"

namespace legged {
namespace {

const std::string kTeams = std::string(LEGGED_SOURCE_DIR) + "/configs/teams";

TEST(BehaviourConfig, EveryTeamLoadsAndOnlyTheBaselinePlaysTheSimpleBehaviour) {
  int teams = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kTeams)) {
    if (entry.path().extension() != ".yaml") continue;
    auto t = TeamConfig::load(entry.path().string());
    ASSERT_TRUE(t) << t.status().message();
    const bool baseline = t->name == "simple";
    EXPECT_EQ(t->behaviour.kind, baseline ? BehaviourKind::kSimple : BehaviourKind::kSeed) << t->name;
    ++teams;
  }
  EXPECT_EQ(teams, 13);  // the 12 RoboCup 2000 teams and the baseline
}

TEST(BehaviourConfig, TeamsKeepTheirCharacter) {
  auto unsw = TeamConfig::load(kTeams + "/unsw.yaml");
  auto lrp = TeamConfig::load(kTeams + "/lrp.yaml");
  auto humboldt = TeamConfig::load(kTeams + "/humboldt.yaml");
  auto cmu = TeamConfig::load(kTeams + "/cmu.yaml");
  ASSERT_TRUE(unsw && lrp && humboldt && cmu);
  EXPECT_TRUE(cmu->behaviour.kick_enabled);  // CMU and Humboldt kick hard
  EXPECT_TRUE(humboldt->behaviour.kick_enabled);
  EXPECT_GT(cmu->behaviour.kick_range_m, unsw->behaviour.kick_range_m);
  EXPECT_FALSE(lrp->behaviour.kick_enabled);  // LRP only dribbles
  EXPECT_GT(humboldt->behaviour.kick_aim_deg, 2 * unsw->behaviour.kick_aim_deg);  // little direction
  EXPECT_GT(humboldt->behaviour.kick_range_m, unsw->behaviour.kick_range_m);
}

std::string write_team(const std::string& name, const std::string& behaviour_yaml) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << "display_name: T\nbehaviour:\n" << behaviour_yaml;
  return path;
}

TEST(BehaviourConfig, AnUnknownKindOrAValueOutOfRangeIsAnErrorNamingTheKey) {
  auto bad_kind = TeamConfig::load(write_team("bad_kind", "  kind: clever\n"));
  ASSERT_FALSE(bad_kind);
  EXPECT_NE(bad_kind.status().message().find("kind"), std::string::npos) << bad_kind.status().message();
  auto bad_range = TeamConfig::load(write_team("bad_range", "  kind: seed\n  find_turns: -1\n"));
  ASSERT_FALSE(bad_range);
  EXPECT_NE(bad_range.status().message().find("find_turns"), std::string::npos);
  auto bad_order =
      TeamConfig::load(write_team("bad_order", "  goalie_clear_start_m: 1.0\n  goalie_clear_end_m: 0.5\n"));
  ASSERT_FALSE(bad_order);
  auto unknown_key = TeamConfig::load(write_team("unknown_key", "  kick_power: 3\n"));
  ASSERT_FALSE(unknown_key);
}

TEST(BehaviourConfig, TheBrainsBehaviourFollowsTheKind) {
  TeamConfig seed;
  seed.behaviour.kind = BehaviourKind::kSeed;
  TeamConfig simple;
  robot::WorldState w;
  robot::RobotInputs in;
  in.game.state = PlayState::kPlaying;
  // No ball anywhere: the seed's goalie searches by rotating, the simple behaviour "search"es.
  auto goalie = robot::make_behaviour({TeamColour::kRed, 1}, seed, RobotModel{}, FieldModel{});
  auto chaser = robot::make_behaviour({TeamColour::kRed, 1}, simple, RobotModel{}, FieldModel{});
  EXPECT_EQ(goalie->decide(w, in).skill, robot::Skill::kGoalieFindRotate);
  EXPECT_EQ(chaser->decide(w, in).skill, robot::Skill::kSearch);
}

}  // namespace
}  // namespace legged
