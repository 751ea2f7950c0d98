#include "referee/tournament/tournament_def.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace legged::referee::tournament {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` as <tmp>/<name> and loads it (the file name is in errors).
Expected<TournamentDef> load_text(const std::string& text, const std::string& name = "robocup2000.yaml") {
  const auto dir = std::filesystem::temp_directory_path() / ("tournament_def_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path) << text;
  auto def = load_tournament(path);
  std::filesystem::remove_all(dir);
  return def;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(TournamentDef, ShippedRobocup2000LoadsWithTheSeedsTwelveTeams) {
  const TournamentDef def = testing::shipped_def();
  EXPECT_EQ(def.name, "robocup2000");
  ASSERT_EQ(def.teams.size(), 12u);
  EXPECT_EQ(def.seed, 2258u);
  EXPECT_EQ(def.half_s, 600.0);
  EXPECT_EQ(def.points.win, 3);
  EXPECT_EQ(def.points.draw, 1);
  EXPECT_EQ(def.points.loss, 0);
  ASSERT_EQ(def.separate.size(), 2u);
  EXPECT_EQ(def.separate[0], (std::vector<std::string>{"lrp", "unsw", "cmu", "osaka"}));
  EXPECT_EQ(def.separate[1], (std::vector<std::string>{"melbourne", "spqr", "essex"}));
  ASSERT_EQ(def.forfeits.size(), 1u);
  EXPECT_TRUE(def.forfeits_against("essex", "unsw"));
  EXPECT_FALSE(def.forfeits_against("essex", "mcgill"));
  EXPECT_FALSE(def.forfeits_against("unsw", "essex"));
  EXPECT_TRUE(validate_tournament(def).ok());
}

TEST(TournamentDef, UnknownKeyIsAnErrorNamingFileAndLine) {
  const std::string text = replace(read_text(testing::shipped_config_path()), "half_s: 600", "half_sec: 600");
  auto def = load_text(text);
  ASSERT_FALSE(def.ok());
  const std::string expected =
      "robocup2000.yaml:" + std::to_string(line_of(text, "half_sec")) + ": half_sec: unknown key";
  EXPECT_NE(def.status().message().find(expected), std::string::npos) << def.status().message();
  EXPECT_NE(def.status().message().find("did you mean 'half_s'"), std::string::npos);
}

TEST(TournamentDef, ForfeitOfATeamNotInTheTournamentIsAnUnknownKey) {
  const std::string text =
      replace(read_text(testing::shipped_config_path()), "  essex: {against: [unsw]}", "  esex: {against: [unsw]}");
  auto def = load_text(text);
  ASSERT_FALSE(def.ok());
  EXPECT_NE(def.status().message().find(":" + std::to_string(line_of(text, "esex")) + ": forfeits.esex: unknown key"),
            std::string::npos)
      << def.status().message();
}

TEST(TournamentDef, ForfeitAgainstAllMeansEveryPoolMatch) {
  auto def = load_text(replace(read_text(testing::shipped_config_path()), "[unsw]}", "[all]}"));
  ASSERT_TRUE(def.ok()) << def.status().message();
  EXPECT_TRUE(def->forfeits_against("essex", "mcgill"));
  EXPECT_TRUE(def->forfeits_against("essex", "unsw"));
}

TEST(TournamentDef, BadValuesAreErrorsAtTheirKey) {
  const std::string base = read_text(testing::shipped_config_path());
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"[melbourne, spqr, essex]", "[melbourne, spqr, rovers]", "new_teams: 'rovers' is not one of the teams"},
      {"spqr, essex]\n\n# Seed 10", "spqr, esssex]\n\n# Seed 10", "forfeits.essex: unknown key"},
      {"teams: [cmu,", "teams: [cmu, cmu,", "teams: expected 12 teams"},
      {"teams: [cmu, lrp, osaka, tokyo,", "teams: [cmu, lrp, osaka, cmu,", "teams: 'cmu' is listed twice"},
      {"top_seeds: [lrp, unsw, cmu, osaka]", "top_seeds: [lrp, unsw, cmu, osaka, tokyo]", "top_seeds: a group of 5"},
      {"{win: 3, draw: 1, loss: 0}", "{win: 1, draw: 1, loss: 0}", "points.win: need win > draw >= loss"},
      {"seed: 2258", "seed: lots", "seed: expected an integer"},
      {"{against: [unsw]}", "{against: [essex]}", "forfeits: 'essex' is not an opponent of 'essex'"},
      {"{against: [unsw]}", "{}", "forfeits.essex.against: missing required key"},
  };
  for (const auto& c : cases) {
    auto def = load_text(replace(base, c.from, c.to));
    ASSERT_FALSE(def.ok()) << c.to;
    EXPECT_NE(def.status().message().find(c.expect), std::string::npos) << def.status().message();
    EXPECT_EQ(def.status().message().rfind("/", 0), 0u) << "names the file: " << def.status().message();
  }
}

TEST(TournamentDef, MissingTeamsAndMissingFileAreErrors) {
  auto def = load_text("seed: 3\n");
  ASSERT_FALSE(def.ok());
  EXPECT_NE(def.status().message().find("teams: missing required key"), std::string::npos) << def.status().message();
  auto missing = load_tournament("/nonexistent/robocup1999.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("cannot open file"), std::string::npos);
}

}  // namespace
}  // namespace legged::referee::tournament
