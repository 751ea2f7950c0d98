#include "referee/tournament/draw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "test_support.h"

namespace legged::referee::tournament {
namespace {

int pool_of(const std::vector<Pool>& pools, const std::string& team) {
  for (size_t p = 0; p < pools.size(); ++p) {
    const auto& t = pools[p].teams;
    if (std::find(t.begin(), t.end(), team) != t.end()) return static_cast<int>(p);
  }
  return -1;
}

TEST(Draw, SatisfiesTheSeedsConstraintsFor200Seeds) {
  TournamentDef def = testing::shipped_def();
  std::set<std::vector<std::string>> distinct_pool_a;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    def.seed = seed;
    auto pools = draw_pools(def);
    ASSERT_TRUE(pools.ok()) << pools.status().message();
    ASSERT_EQ(pools->size(), 4u);
    std::multiset<std::string> all;
    for (size_t p = 0; p < pools->size(); ++p) {
      const Pool& pool = (*pools)[p];
      EXPECT_EQ(pool.letter, static_cast<char>('A' + p));
      ASSERT_EQ(pool.teams.size(), 3u);
      all.insert(pool.teams.begin(), pool.teams.end());
      auto lots = pool.lots;
      auto teams = pool.teams;
      std::sort(lots.begin(), lots.end());
      std::sort(teams.begin(), teams.end());
      EXPECT_EQ(lots, teams);
    }
    EXPECT_EQ(all, std::multiset<std::string>(def.teams.begin(), def.teams.end()));
    for (const auto& group : def.separate) {
      std::set<int> used;
      for (const auto& t : group) EXPECT_TRUE(used.insert(pool_of(*pools, t)).second) << t << " seed " << seed;
    }
    // The top seeds head their pools (they are drawn first).
    for (const auto& pool : *pools) {
      const auto& top = def.separate[0];
      EXPECT_NE(std::find(top.begin(), top.end(), pool.teams[0]), top.end());
    }
    distinct_pool_a.insert((*pools)[0].teams);
  }
  EXPECT_GT(distinct_pool_a.size(), 50u) << "the seed should change the draw";
}

TEST(Draw, IsDeterministicAndIndependentOfTheConfigsTeamOrder) {
  TournamentDef def = testing::shipped_def();
  auto a = draw_pools(def);
  auto b = draw_pools(def);
  std::reverse(def.teams.begin(), def.teams.end());
  auto c = draw_pools(def);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (size_t p = 0; p < 4; ++p) {
    EXPECT_EQ((*a)[p].teams, (*b)[p].teams);
    EXPECT_EQ((*a)[p].lots, (*b)[p].lots);
    EXPECT_EQ((*a)[p].teams, (*c)[p].teams);
  }
}

TEST(Draw, ShippedSeedGivesTheSeedsPoolC) {
  auto pools = draw_pools(testing::shipped_def());
  ASSERT_TRUE(pools.ok());
  auto c = (*pools)[2].teams;
  std::sort(c.begin(), c.end());
  EXPECT_EQ(c, (std::vector<std::string>{"essex", "mcgill", "unsw"}));
}

TEST(Draw, ConstraintsThatCannotBeMetAreAnError) {
  const TournamentDef def = testing::shipped_def();
  // cmu, lrp, unsw and osaka take one pool each, and tokyo must avoid all of them.
  const std::vector<std::vector<std::string>> separate = {
      {"cmu", "lrp", "unsw", "osaka"}, {"cmu", "tokyo"}, {"lrp", "tokyo"}, {"unsw", "tokyo"}, {"osaka", "tokyo"}};
  auto pools = draw_pools(def.teams, separate, 7);
  ASSERT_FALSE(pools.ok());
  EXPECT_NE(pools.status().message().find("draw: the separate groups cannot all be kept in different pools"),
            std::string::npos)
      << pools.status().message();
  auto five = draw_pools(def.teams, {{"cmu", "lrp", "unsw", "osaka", "tokyo"}}, 7);
  EXPECT_FALSE(five.ok());
  auto eleven = draw_pools(std::vector<std::string>(def.teams.begin(), def.teams.end() - 1), {}, 7);
  ASSERT_FALSE(eleven.ok());
  EXPECT_NE(eleven.status().message().find("need 12 teams, got 11"), std::string::npos);
}

}  // namespace
}  // namespace legged::referee::tournament
