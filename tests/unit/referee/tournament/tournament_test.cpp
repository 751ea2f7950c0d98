#include "referee/tournament/tournament.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "test_support.h"

namespace legged::referee::tournament {
namespace {

using testing::play_all;
using testing::random_results;
using testing::shipped_def;

MatchResult score(int home, int away) { return MatchResult{home, away, std::nullopt, ForfeitBy::kNone}; }

int pool_of(const Tournament& t, const std::string& team) {
  for (size_t p = 0; p < t.pools().size(); ++p) {
    const auto& teams = t.pools()[p].teams;
    if (std::find(teams.begin(), teams.end(), team) != teams.end()) return static_cast<int>(p);
  }
  return -1;
}

TEST(Tournament, ListsTheRoundRobinFirstWithStableIdsAndRecordsTheForfeit) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok()) << t.status().message();
  const auto fixtures = t->fixtures();
  ASSERT_EQ(fixtures.size(), 20u);
  const std::vector<std::string> ko = {"qf-1", "qf-2", "qf-3", "qf-4", "sf-1", "sf-2", "third", "final"};
  for (size_t i = 0; i < ko.size(); ++i) EXPECT_EQ(fixtures[12 + i].id, ko[i]);
  EXPECT_EQ(fixtures[0].id, "pool-A-1");
  EXPECT_EQ(fixtures[11].id, "pool-D-3");
  // Pool C holds unsw, mcgill and essex; essex forfeits to unsw (seed 10.1.2).
  int forfeits = 0;
  for (const auto& f : fixtures) {
    const MatchResult* r = t->result(f.id);
    if (!r) continue;
    ++forfeits;
    EXPECT_EQ(f.pool, 2);
    EXPECT_EQ(r->forfeit, f.home == "essex" ? ForfeitBy::kHome : ForfeitBy::kAway);
    EXPECT_EQ(t->winner(f.id), std::optional<std::string>("unsw"));
  }
  EXPECT_EQ(forfeits, 1);
  const auto next = t->next_matches();
  EXPECT_EQ(next.size(), 11u);
  for (const auto& f : next) EXPECT_EQ(f.stage, Stage::kPool);
  // Match seeds differ and depend only on the tournament seed.
  std::set<uint64_t> seeds;
  for (const auto& f : fixtures) seeds.insert(f.match_seed);
  EXPECT_EQ(seeds.size(), 20u);
  EXPECT_EQ(fixtures[5].match_seed, match_seed(2258, 5));
}

TEST(Tournament, EveryTeamPlaysEachPoolMateOnce) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok());
  std::map<std::set<std::string>, int> pairs;
  std::map<std::string, int> home_games;
  for (const auto& f : t->fixtures()) {
    if (f.knockout()) continue;
    EXPECT_EQ(pool_of(*t, f.home), f.pool);
    EXPECT_EQ(pool_of(*t, f.away), f.pool);
    EXPECT_NE(f.home, f.away);
    ++pairs[{f.home, f.away}];
    ++home_games[f.home];
  }
  EXPECT_EQ(pairs.size(), 12u);
  for (const auto& [pair, n] : pairs) EXPECT_EQ(n, 1);
  for (const auto& [team, n] : home_games) EXPECT_EQ(n, 1) << team << " is home once";
}

TEST(Tournament, ScriptedTournamentReachesAChampionAndAThirdPlace) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok());
  // Pools: the home side wins 2-1. Knockout: 1-1, home wins on penalties.
  play_all(&*t, [](const Fixture& f) {
    MatchResult r = score(f.knockout() ? 1 : 2, 1);
    if (f.knockout()) r.shootout = testing::home_wins_shootout();
    return r;
  });
  EXPECT_TRUE(t->finished());
  EXPECT_TRUE(t->next_matches().empty());
  auto p = t->placings();
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->champion, t->fixture("final")->home);
  EXPECT_EQ(p->runner_up, t->fixture("final")->away);
  EXPECT_EQ(p->third, t->fixture("third")->home);
  EXPECT_EQ(p->fourth, t->fixture("third")->away);
  EXPECT_EQ(std::set<std::string>({p->champion, p->runner_up, p->third, p->fourth}).size(), 4u);
  // In every pool everyone won once at home 2-1: lots decide, and the third is out.
  const auto out = t->eliminated_in_pools();
  ASSERT_EQ(out.size(), 4u);
  for (const auto& f : t->fixtures()) {
    if (f.stage != Stage::kQuarterFinal) continue;
    for (const auto& team : out) {
      EXPECT_NE(f.home, team);
      EXPECT_NE(f.away, team);
    }
  }
}

TEST(Tournament, QuarterFinalsPairFirstsWithSecondsOfAnotherPoolFor200Seeds) {
  TournamentDef def = shipped_def();
  for (uint64_t seed = 0; seed < 200; ++seed) {
    def.seed = seed;
    auto t = Tournament::create(def);
    ASSERT_TRUE(t.ok());
    play_all(&*t, random_results(seed));
    ASSERT_TRUE(t->finished()) << "seed " << seed;
    ASSERT_TRUE(t->placings().has_value());
    std::set<std::string> quarter_finalists;
    for (int q = 1; q <= 4; ++q) {
      const Fixture f = *t->fixture("qf-" + std::to_string(q));
      EXPECT_NE(pool_of(*t, f.home), pool_of(*t, f.away)) << "seed " << seed << " " << f.id;
      EXPECT_EQ(t->standings(pool_of(*t, f.home))[0].team, f.home);
      EXPECT_EQ(t->standings(pool_of(*t, f.away))[1].team, f.away);
      quarter_finalists.insert({f.home, f.away});
    }
    EXPECT_EQ(quarter_finalists.size(), 8u);
    // Pool-mates are in opposite halves: they cannot meet in a semi-final.
    for (const char* sf : {"sf-1", "sf-2"}) {
      const Fixture f = *t->fixture(sf);
      EXPECT_NE(pool_of(*t, f.home), pool_of(*t, f.away)) << "seed " << seed << " " << sf;
    }
  }
}

TEST(Tournament, RefusesInvalidResultsWithClearMessagesAndKeepsItsState) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok());
  const Fixture a1 = *t->fixture("pool-A-1");
  auto expect_refused = [&](const std::string& id, const MatchResult& r, const std::string& message) {
    const auto before = t->next_matches().size();
    const Status s = t->record(id, r);
    ASSERT_FALSE(s.ok()) << id;
    EXPECT_NE(s.message().find(message), std::string::npos) << s.message();
    EXPECT_EQ(t->next_matches().size(), before);
  };
  expect_refused("pool-E-1", score(1, 0), "record: unknown match 'pool-E-1' (matches: pool-A-1, ");
  expect_refused("sf-1", score(1, 0), "record: sf-1 (teams not known): cannot be played yet, waiting for qf-1, qf-3");
  expect_refused("qf-3", score(1, 0), "cannot be played yet, waiting for pool C, pool D");
  expect_refused("pool-A-1", score(-1, 0), "goals must be in [0, 999]");
  MatchResult pens = score(1, 1);
  pens.shootout = testing::home_wins_shootout();
  expect_refused("pool-A-1", pens, "a round-robin match has no shoot-out");
  MatchResult forfeit = score(3, 0);
  forfeit.forfeit = ForfeitBy::kAway;
  expect_refused("pool-A-1", forfeit, "forfeits come from the tournament config");
  ASSERT_TRUE(t->record("pool-A-1", score(2, 0)).ok());
  expect_refused("pool-A-1", score(1, 0),
                 "record: pool-A-1 (" + a1.home + " v " + a1.away + "): already has a result, 2-0");
  int forfeits = 0;
  for (const auto& f : t->fixtures()) {
    const MatchResult* r = t->result(f.id);
    if (!r || r->forfeit == ForfeitBy::kNone) continue;
    ++forfeits;
    expect_refused(f.id, score(1, 0),
                   "already has a result, " + std::string(f.home == "unsw" ? "3-0" : "0-3") + " (forfeit)");
  }
  EXPECT_EQ(forfeits, 1);
}

TEST(Tournament, KnockoutDrawNeedsAValidShootout) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok());
  for (const auto& f : t->next_matches()) ASSERT_TRUE(t->record(f.id, score(1, 0)).ok());
  ASSERT_EQ(t->next_matches().size(), 4u);
  const Fixture qf = *t->fixture("qf-1");
  Status s = t->record("qf-1", score(2, 2));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            "record: qf-1 (" + qf.home + " v " + qf.away + "): a knockout match drawn 2-2 needs a shoot-out result");
  MatchResult bad = score(2, 2);
  bad.shootout = Shootout{{true, true, true, true}, {false, false, false, false}};
  s = t->record("qf-1", bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("kicks continue after the shoot-out was decided"), std::string::npos) << s.message();
  MatchResult not_drawn = score(2, 1);
  not_drawn.shootout = testing::home_wins_shootout();
  s = t->record("qf-1", not_drawn);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("a shoot-out only follows a draw, not 2-1"), std::string::npos);
  EXPECT_EQ(t->result("qf-1"), nullptr);
  MatchResult away_pens = score(2, 2);
  away_pens.shootout = testing::away_wins_shootout();
  ASSERT_TRUE(t->record("qf-1", away_pens).ok());
  EXPECT_EQ(t->winner("qf-1"), std::optional<std::string>(qf.away));
  EXPECT_EQ(t->loser("qf-1"), std::optional<std::string>(qf.home));
}

TEST(Tournament, LastOfEachPoolIsOutAndQuarterFinalBecomesPlayableWithItsPools) {
  auto t = Tournament::create(shipped_def());
  ASSERT_TRUE(t.ok());
  for (int k = 1; k <= 3; ++k) {
    for (char pool : {'A', 'B'}) {
      ASSERT_TRUE(t->record(std::string("pool-") + pool + "-" + std::to_string(k), score(k, 0)).ok());
    }
  }
  // Pools A and B are complete: qf-1 and qf-2 can be played, qf-3 and qf-4 not.
  std::vector<std::string> ko;
  for (const auto& f : t->next_matches()) {
    if (f.knockout()) ko.push_back(f.id);
  }
  EXPECT_EQ(ko, (std::vector<std::string>{"qf-1", "qf-2"}));
  EXPECT_EQ(t->eliminated_in_pools().size(), 2u);
  // pool-X-1: t0 beats t1 1-0, pool-X-2: t2 beats t0 2-0, pool-X-3: t1 beats t2 3-0.
  // Everyone 3 points; goal difference t1 +2, t2 -1, t0 -1; t2 above t0 on goals for.
  const Pool& a = t->pools()[0];
  const auto table = t->standings(0);
  EXPECT_EQ(table[0].team, a.teams[1]);
  EXPECT_EQ(table[1].team, a.teams[2]);
  EXPECT_EQ(table[2].team, a.teams[0]);
  EXPECT_EQ(t->eliminated_in_pools()[0], a.teams[0]);
  EXPECT_EQ(t->fixture("qf-1")->home, a.teams[1]);
  EXPECT_EQ(t->fixture("qf-2")->away, a.teams[2]);
}

TEST(Tournament, InvalidDefinitionsAreRefused) {
  TournamentDef def = shipped_def();
  def.teams.pop_back();
  auto t = Tournament::create(def);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().message(), "tournament: teams: expected 12 teams (4 pools of 3), got 11");
  auto pools = Tournament::create_with_pools(shipped_def(), {});
  EXPECT_FALSE(pools.ok());
}

}  // namespace
}  // namespace legged::referee::tournament
