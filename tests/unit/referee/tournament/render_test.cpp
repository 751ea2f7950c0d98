#include "referee/tournament/render.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace legged::referee::tournament {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Render, BracketShowsWhereUnknownTeamsComeFrom) {
  auto t = Tournament::create(testing::shipped_def());
  ASSERT_TRUE(t.ok());
  const std::string md = bracket_markdown(*t);
  EXPECT_TRUE(has(md, "| qf-1 | quarter-final | (pool A1) | (pool B2) |  |  |")) << md;
  EXPECT_TRUE(has(md, "| sf-2 | semi-final | (winner qf-2) | (winner qf-4) |")) << md;
  EXPECT_TRUE(has(md, "| third | third-place play-off | (loser sf-1) | (loser sf-2) |")) << md;
  const std::string pools = pool_tables_markdown(*t);
  EXPECT_TRUE(has(pools, "### Pool C (in progress)"));
  EXPECT_TRUE(has(pools, "| 1 | unsw | 1 | 1 | 0 | 0 | 3 | 0 | 3 | 3 |")) << pools;
  EXPECT_TRUE(has(pools, "(forfeit)"));
}

TEST(Render, FinishedTournamentReportsPlacingsInMarkdownAndJson) {
  auto t = Tournament::create(testing::shipped_def());
  ASSERT_TRUE(t.ok());
  testing::play_all(&*t, testing::random_results(3));
  ASSERT_TRUE(t->finished());
  const auto p = *t->placings();
  const std::string md = report_markdown(*t);
  EXPECT_TRUE(has(md, "# RoboCup 2000 Sony Legged League"));
  EXPECT_TRUE(has(md, "## Placings\n\n1. " + p.champion + "\n2. " + p.runner_up + "\n3. " + p.third));
  EXPECT_TRUE(has(md, "qualified"));
  EXPECT_TRUE(has(md, "| out |"));

  const auto bracket = bracket_json(*t);
  EXPECT_EQ(bracket["placings"]["champion"], p.champion);
  ASSERT_EQ(bracket["matches"].size(), 8u);
  EXPECT_EQ(bracket["matches"][7]["id"], "final");
  EXPECT_EQ(bracket["matches"][7]["winner"], p.champion);
  const auto tables = pool_tables_json(*t);
  ASSERT_EQ(tables.size(), 4u);
  for (const auto& pool : tables) {
    EXPECT_TRUE(pool["complete"].get<bool>());
    EXPECT_TRUE(pool["rows"][1]["qualified"].get<bool>());
    EXPECT_FALSE(pool["rows"][2]["qualified"].get<bool>());
  }
}

TEST(Render, ScoreText) {
  MatchResult r{1, 1, Shootout{{true, true, true, true, false}, {true, true, true, false, false}}, ForfeitBy::kNone};
  EXPECT_EQ(score_text(r), "1-1 (4-3 pens)");
  EXPECT_EQ(score_text(MatchResult{3, 0, std::nullopt, ForfeitBy::kAway}), "3-0 (forfeit)");
}

}  // namespace
}  // namespace legged::referee::tournament
