// The TournamentState sample (tournament_state_msg.h): what a monitor that
// joins reads of the pools, the bracket and the matches in play.
#include "referee/app/tournament/tournament_state_msg.h"

#include <gtest/gtest.h>

#include "referee/tournament/tournament_def.h"

namespace legged::referee {
namespace {

namespace tour = tournament;

tour::Tournament shipped() {
  auto def = tour::load_tournament(std::string(LEGGED_SOURCE_DIR) + "/configs/tournaments/robocup2000.yaml");
  EXPECT_TRUE(def.ok()) << def.status().message();
  auto t = tour::Tournament::create(*def);
  EXPECT_TRUE(t.ok()) << t.status().message();
  return *t;
}

const msg::TournamentMatch& match_of(const msg::TournamentState& m, const std::string& id) {
  for (const auto& x : m.matches()) {
    if (x.id() == id) return x;
  }
  ADD_FAILURE() << id << " not in the state";
  return m.matches()[0];
}

TEST(TournamentStateMsg, NamesEveryMatchInScheduleOrderWithTheForfeitAndTheLiveScoreOfThoseInPlay) {
  tour::Tournament t = shipped();
  const std::vector<tour::Fixture> fixtures = t.fixtures();
  ASSERT_EQ(fixtures.size(), 20u);
  std::map<std::string, MatchLive> live;
  MatchLive playing;
  playing.status = MatchStatus::kPlaying;
  playing.domain = 131;
  playing.attempt = 1;
  playing.home_goals = 2;
  playing.away_goals = 1;
  playing.half = 2;
  playing.half_remaining_s = 12.5;
  playing.tick = 812;
  live["pool-A-1"] = playing;
  MatchLive scheduled;
  scheduled.status = MatchStatus::kScheduled;
  scheduled.domain = 132;
  scheduled.attempt = 1;
  live["pool-A-2"] = scheduled;

  const msg::TournamentState m = to_state_msg(t, live, {"/tmp/out", 2, false, ""}, {{"pool-C-1", "/tmp/x.json"}});
  for (size_t i = 0; i < fixtures.size(); ++i) EXPECT_EQ(m.matches()[i].id(), fixtures[i].id);
  EXPECT_EQ(m.jobs(), 2);
  EXPECT_FALSE(m.finished());
  const msg::TournamentMatch& a1 = match_of(m, "pool-A-1");
  EXPECT_EQ(a1.status(), msg::MATCH_STATUS_PLAYING);
  EXPECT_EQ(a1.domain(), 131);
  EXPECT_EQ(a1.home_goals(), 2);
  EXPECT_EQ(a1.away_goals(), 1);
  EXPECT_EQ(a1.half(), 2);
  EXPECT_DOUBLE_EQ(a1.half_remaining_s(), 12.5);
  EXPECT_EQ(a1.tick(), 812);
  EXPECT_EQ(a1.home_team(), fixtures[0].home);
  EXPECT_EQ(a1.seed(), fixtures[0].match_seed);
  EXPECT_EQ(match_of(m, "pool-A-2").status(), msg::MATCH_STATUS_SCHEDULED);
  EXPECT_EQ(match_of(m, "pool-A-3").status(), msg::MATCH_STATUS_WAITING);
  EXPECT_EQ(match_of(m, "pool-A-3").domain(), -1);
  // The config's forfeit (Essex v UNSW) is recorded, never played.
  const msg::TournamentMatch& c1 = match_of(m, "pool-C-1");
  EXPECT_EQ(c1.status(), msg::MATCH_STATUS_FORFEIT);
  EXPECT_EQ(c1.result_path(), "/tmp/x.json");
  // The bracket's teams are not known yet.
  EXPECT_EQ(match_of(m, "final").home_team(), "");
  EXPECT_EQ(match_of(m, "qf-1").stage(), "quarter-final");
}

TEST(TournamentStateMsg, ARecordedResultOverridesTheLiveScoreAndTheTablesCountIt) {
  tour::Tournament t = shipped();
  const tour::Fixture f = t.fixtures()[0];
  ASSERT_TRUE(t.record(f.id, tour::MatchResult{3, 0, std::nullopt, tour::ForfeitBy::kNone}).ok());
  MatchLive stale;
  stale.status = MatchStatus::kFinished;
  stale.home_goals = 1;  // a live score from before the last goal
  const msg::TournamentState m = to_state_msg(t, {{f.id, stale}}, {}, {});
  const msg::TournamentMatch& a1 = match_of(m, f.id);
  EXPECT_EQ(a1.status(), msg::MATCH_STATUS_FINISHED);
  EXPECT_EQ(a1.home_goals(), 3);
  EXPECT_EQ(a1.away_goals(), 0);
  ASSERT_EQ(m.pools()[0].name(), "A");
  EXPECT_EQ(m.pools()[0].rows()[0].team(), f.home);
  EXPECT_EQ(m.pools()[0].rows()[0].points(), 3);
  EXPECT_EQ(m.pools()[0].rows()[0].goals_for(), 3);
  EXPECT_FALSE(m.pools()[0].complete());
}

TEST(TournamentStateMsg, AFinishedTournamentNamesItsPlacingsAndEveryKnockoutWinner) {
  tour::Tournament t = shipped();
  for (auto next = t.next_matches(); !next.empty(); next = t.next_matches()) {
    for (const auto& f : next) ASSERT_TRUE(t.record(f.id, {f.index % 3 + 1, 0, std::nullopt, tour::ForfeitBy::kNone}).ok());
  }
  ASSERT_TRUE(t.finished());
  const msg::TournamentState m = to_state_msg(t, {}, {}, {});
  EXPECT_TRUE(m.finished());
  const auto placings = t.placings();
  ASSERT_TRUE(placings);
  EXPECT_EQ(m.champion(), placings->champion);
  EXPECT_EQ(m.fourth(), placings->fourth);
  EXPECT_EQ(match_of(m, "final").winner(), placings->champion);
  EXPECT_EQ(match_of(m, "final").home_team(), t.fixture("final")->home);
}

}  // namespace
}  // namespace legged::referee
