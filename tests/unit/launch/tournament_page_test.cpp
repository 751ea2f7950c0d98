// The tournament page's state as JSON (tournament_page.h): what the page
// draws, with the status names it knows.
#include "launch/tournament/tournament_page.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace legged::launch {
namespace {

TEST(TournamentPage, TheStateAsJsonNamesEveryMatchWithItsStatusScoreAndPaths) {
  msg::TournamentState s;
  s.revision(7);
  s.name("robocup2000");
  s.pools()[0].name("A");
  s.pools()[0].rows()[0].team("cmu");
  s.pools()[0].rows()[0].points(4);
  msg::TournamentMatch& a1 = s.matches()[0];
  a1.id("pool-A-1");
  a1.stage("pool");
  a1.home_team("cmu");
  a1.away_team("melbourne");
  a1.status(msg::MATCH_STATUS_PLAYING);
  a1.domain(131);
  a1.home_goals(2);
  a1.half(2);
  a1.half_remaining_s(12.5);
  msg::TournamentMatch& f = s.matches()[19];
  f.id("final");
  f.stage("final");
  f.status(msg::MATCH_STATUS_FINISHED);
  f.has_shootout(true);
  f.shootout_home(4);
  f.shootout_away(3);
  f.winner("cmu");
  f.log_path("/out/matches/final.mcap");
  const nlohmann::json j = nlohmann::json::parse(tournament_state_json(s));
  EXPECT_EQ(j["revision"], 7);
  EXPECT_EQ(j["pools"][0]["name"], "A");
  EXPECT_EQ(j["pools"][0]["rows"][0]["team"], "cmu");
  EXPECT_EQ(j["pools"][0]["rows"][0]["points"], 4);
  ASSERT_EQ(j["matches"].size(), 2u) << "matches without an id are left out";
  EXPECT_EQ(j["matches"][0]["id"], "pool-A-1");
  EXPECT_EQ(j["matches"][0]["status"], "playing");
  EXPECT_EQ(j["matches"][0]["home"], "cmu");
  EXPECT_EQ(j["matches"][0]["home_goals"], 2);
  EXPECT_EQ(j["matches"][0]["domain"], 131);
  EXPECT_DOUBLE_EQ(j["matches"][0]["half_remaining_s"].get<double>(), 12.5);
  EXPECT_EQ(j["matches"][1]["status"], "finished");
  EXPECT_EQ(j["matches"][1]["winner"], "cmu");
  EXPECT_EQ(j["matches"][1]["shootout_home"], 4);
  EXPECT_EQ(j["matches"][1]["log_path"], "/out/matches/final.mcap");
}

}  // namespace
}  // namespace legged::launch
