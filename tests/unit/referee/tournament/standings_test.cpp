#include "referee/tournament/standings.h"

#include <gtest/gtest.h>

namespace legged::referee::tournament {
namespace {

Pool abc(std::vector<std::string> lots = {"a", "b", "c"}) { return Pool{'A', {"a", "b", "c"}, std::move(lots)}; }

PlayedMatch m(const std::string& home, int hg, int ag, const std::string& away) {
  return PlayedMatch{home, away, MatchResult{hg, ag, std::nullopt, ForfeitBy::kNone}};
}

std::vector<std::string> order(const std::vector<StandingRow>& rows) {
  std::vector<std::string> teams;
  for (const auto& r : rows) teams.push_back(r.team);
  return teams;
}

const PointsDef kPoints;

TEST(Standings, PointsDecideFirstWithThreeOneZero) {
  // c beats everyone, a draws b: c 6, a 1, b 1 with b ahead of a on goal difference.
  const auto rows = pool_standings(abc(), {m("a", 1, 1, "b"), m("c", 1, 0, "a"), m("b", 0, 2, "c")}, kPoints);
  EXPECT_EQ(order(rows), (std::vector<std::string>{"c", "a", "b"}));
  EXPECT_EQ(rows[0].points, 6);
  EXPECT_EQ(rows[1].points, 1);
  EXPECT_EQ(rows[0].won, 2);
  EXPECT_EQ(rows[1].drawn, 1);
  EXPECT_EQ(rows[1].lost, 1);
  EXPECT_EQ(rows[0].above_next_by, TieBreak::kPoints);
  EXPECT_EQ(rows[1].above_next_by, TieBreak::kGoalDifference);  // a -1, b -2
  EXPECT_EQ(rows[2].above_next_by, TieBreak::kNone);
}

TEST(Standings, GoalDifferenceDecidesLevelPoints) {
  // A cycle: everyone 3 points; goal differences +2, 0, -2 reversed from lots.
  const auto rows =
      pool_standings(abc({"a", "b", "c"}), {m("c", 3, 0, "a"), m("a", 1, 0, "b"), m("b", 2, 1, "c")}, kPoints);
  // a: +1-3 = -2, b: -1+1 = 0, c: +3-1 = +2.
  EXPECT_EQ(order(rows), (std::vector<std::string>{"c", "b", "a"}));
  EXPECT_EQ(rows[0].above_next_by, TieBreak::kGoalDifference);
  EXPECT_EQ(rows[1].above_next_by, TieBreak::kGoalDifference);
}

TEST(Standings, GoalsForDecideLevelPointsAndGoalDifference) {
  // b and a both 4 points and +1; b scored 5, a 3.
  const auto rows = pool_standings(abc(), {m("a", 2, 2, "b"), m("b", 3, 2, "c"), m("a", 1, 0, "c")}, kPoints);
  EXPECT_EQ(order(rows), (std::vector<std::string>{"b", "a", "c"}));
  EXPECT_EQ(rows[0].goals_for, 5);
  EXPECT_EQ(rows[1].goals_for, 3);
  EXPECT_EQ(rows[0].above_next_by, TieBreak::kGoalsFor);
  EXPECT_EQ(rows[1].above_next_by, TieBreak::kPoints);
}

TEST(Standings, HeadToHeadDecidesTeamsLevelOnPointsGoalDifferenceAndGoalsFor) {
  // All 3 points and 0 goal difference; c scored 3, a and b 2 each. b beat a,
  // and lots (a first) would have put a above b.
  const auto rows =
      pool_standings(abc({"a", "b", "c"}), {m("b", 1, 0, "a"), m("a", 2, 1, "c"), m("c", 2, 1, "b")}, kPoints);
  EXPECT_EQ(order(rows), (std::vector<std::string>{"c", "b", "a"}));
  EXPECT_EQ(rows[0].above_next_by, TieBreak::kGoalsFor);
  EXPECT_EQ(rows[1].above_next_by, TieBreak::kHeadToHead);
}

TEST(Standings, LotsDecideATieNothingElseBreaks) {
  const std::vector<PlayedMatch> cycle = {m("a", 1, 0, "b"), m("b", 1, 0, "c"), m("c", 1, 0, "a")};
  const auto rows = pool_standings(abc({"c", "a", "b"}), cycle, kPoints);
  EXPECT_EQ(order(rows), (std::vector<std::string>{"c", "a", "b"}));
  EXPECT_EQ(rows[0].above_next_by, TieBreak::kLots);
  EXPECT_EQ(rows[1].above_next_by, TieBreak::kLots);
  // Same results, other lots: the lots alone move the order.
  EXPECT_EQ(order(pool_standings(abc({"b", "c", "a"}), cycle, kPoints)), (std::vector<std::string>{"b", "c", "a"}));
  // A two-team tie whose head-to-head match was drawn also goes to lots.
  const auto drawn =
      pool_standings(abc({"b", "a", "c"}), {m("a", 1, 1, "b"), m("a", 1, 0, "c"), m("b", 1, 0, "c")}, kPoints);
  EXPECT_EQ(order(drawn), (std::vector<std::string>{"b", "a", "c"}));
  EXPECT_EQ(drawn[0].above_next_by, TieBreak::kLots);
}

TEST(Standings, ForfeitIsALossForTheForfeitingSide) {
  MatchResult forfeit{3, 0, std::nullopt, ForfeitBy::kAway};
  const auto rows = pool_standings(abc(), {PlayedMatch{"a", "c", forfeit}}, kPoints);
  EXPECT_EQ(rows[0].team, "a");
  EXPECT_EQ(rows[0].points, 3);
  EXPECT_EQ(rows[0].won, 1);
  EXPECT_EQ(rows.back().team, "c");
  EXPECT_EQ(rows.back().lost, 1);
  EXPECT_EQ(rows.back().goals_against, 3);
  MatchResult both{0, 0, std::nullopt, ForfeitBy::kBoth};
  EXPECT_EQ(home_points(both, kPoints), 0);
  EXPECT_EQ(away_points(both, kPoints), 0);
}

TEST(Standings, UnplayedMatchesCountForNothing) {
  const auto rows = pool_standings(abc({"b", "c", "a"}), {}, kPoints);
  EXPECT_EQ(order(rows), (std::vector<std::string>{"b", "c", "a"}));
  for (const auto& r : rows) EXPECT_EQ(r.played, 0);
}

}  // namespace
}  // namespace legged::referee::tournament
