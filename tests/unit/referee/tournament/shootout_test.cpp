#include "referee/tournament/shootout.h"

#include <gtest/gtest.h>

#include <string>

namespace legged::referee::tournament {
namespace {

// Kicks from a script: "GGM" = goal, goal, miss for each side in turn.
KickFn script(const std::string& home, const std::string& away, std::vector<Kick>* log = nullptr) {
  return [=](const Kick& k) {
    if (log) log->push_back(k);
    const std::string& s = k.side == Side::kHome ? home : away;
    EXPECT_LE(k.number, static_cast<int>(s.size())) << "kick beyond the script";
    return k.number <= static_cast<int>(s.size()) && s[k.number - 1] == 'G';
  };
}

TEST(Shootout, ThreeNilAfterThreeKicksEachStopsEarly) {
  auto s = run_shootout(script("GGGGG", "MMMMM"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 3u);
  EXPECT_EQ(s->away_kicks.size(), 3u);
  EXPECT_EQ(s->home_goals(), 3);
  EXPECT_EQ(s->away_goals(), 0);
  EXPECT_TRUE(s->home_won());
}

TEST(Shootout, StopsAfterAHomeKickWhenAwayCannotCatchUp) {
  // After three each 3-1; home's fourth makes 4-1 with away two kicks left.
  auto s = run_shootout(script("GGGGG", "GMMGG"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 4u);
  EXPECT_EQ(s->away_kicks.size(), 3u);
  EXPECT_EQ(s->home_goals(), 4);
}

TEST(Shootout, StopsAfterHomesKickWhenHomeCannotCatchUp) {
  // 1-3 after home's fourth miss: home has one kick left, away leads by two.
  auto s = run_shootout(script("GMMMG", "GGGGG"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 4u);
  EXPECT_EQ(s->away_kicks.size(), 3u);
  EXPECT_FALSE(s->home_won());
}

TEST(Shootout, OneGoalLeadWithAKickLeftGoesOn) {
  // 4-3 after home's fifth: away's fifth could still level it.
  auto s = run_shootout(script("GGGGG", "GGGGM"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 5u);
  EXPECT_EQ(s->away_kicks.size(), 5u);
  EXPECT_EQ(s->home_goals(), 5);
  EXPECT_EQ(s->away_goals(), 4);
}

TEST(Shootout, SuddenDeathContinuesUntilOneScoresAndTheOtherMisses) {
  // 5-5, then rounds 6 (both score), 7 (both miss), 8 (home misses, away scores).
  std::vector<Kick> log;
  auto s = run_shootout(script("GGGGGGMM", "GGGGGGMG", &log));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 8u);
  EXPECT_EQ(s->away_kicks.size(), 8u);
  EXPECT_EQ(s->home_goals(), 6);
  EXPECT_EQ(s->away_goals(), 7);
  ASSERT_EQ(log.size(), 16u);
  for (size_t i = 0; i < log.size(); ++i) {
    EXPECT_EQ(log[i].side, i % 2 == 0 ? Side::kHome : Side::kAway) << "home kicks first in every round";
    EXPECT_EQ(log[i].number, static_cast<int>(i / 2) + 1);
    EXPECT_EQ(log[i].sudden_death, i >= 10);
  }
}

TEST(Shootout, SuddenDeathHomeGoalIsAnsweredBeforeDeciding) {
  auto s = run_shootout(script("MMMMMG", "MMMMMM"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->home_kicks.size(), 6u);
  EXPECT_EQ(s->away_kicks.size(), 6u) << "away takes its sudden-death reply";
  EXPECT_TRUE(s->home_won());
}

TEST(Shootout, EndlessSuddenDeathIsAnError) {
  auto s = run_shootout([](const Kick&) { return true; }, 10);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), "shoot-out: still level after 10 sudden-death rounds");
}

TEST(Shootout, StillLevelAfterTheCapIsDecidedByTheLot) {
  int lots = 0;
  auto s = run_shootout([](const Kick&) { return false; }, 3, [&] {
    ++lots;
    return Side::kAway;
  });
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(lots, 1);
  EXPECT_EQ(s->home_kicks.size(), 8u);  // five each and three sudden-death rounds
  EXPECT_EQ(s->away_kicks.size(), 8u);
  ASSERT_TRUE(s->by_lot.has_value());
  EXPECT_FALSE(s->home_won());
  EXPECT_TRUE(validate_shootout(*s, 3).ok());
  // The lot is drawn only at the cap, never when the kicks decide.
  auto decided = run_shootout(script("GGG", "MMM"), 3, [&] {
    ++lots;
    return Side::kAway;
  });
  ASSERT_TRUE(decided.ok());
  EXPECT_FALSE(decided->by_lot.has_value());
  EXPECT_EQ(lots, 1);
}

TEST(Shootout, ValidateRefusesALotTheKicksDidNotNeed) {
  Shootout s{{true, true, true}, {false, false, false}};
  s.by_lot = Side::kAway;
  Status st = validate_shootout(s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("a lot is recorded but the kicks decided it"), std::string::npos) << st.message();
}

TEST(Shootout, StoppingRule) {
  EXPECT_FALSE(shootout_decided(0, 0, 0, 0));
  EXPECT_FALSE(shootout_decided(3, 3, 0, 2));  // away has three left
  EXPECT_TRUE(shootout_decided(3, 3, 0, 3));   // away has two left
  EXPECT_FALSE(shootout_decided(5, 5, 5, 5));  // level after five: sudden death
  EXPECT_FALSE(shootout_decided(6, 6, 5, 5));  // away replies
  EXPECT_TRUE(shootout_decided(6, 6, 5, 6));
  EXPECT_FALSE(shootout_decided(6, 6, 6, 6));
}

TEST(Shootout, ValidateAcceptsExactlyTheShootoutsTheRulesProduce) {
  EXPECT_TRUE(validate_shootout(*run_shootout(script("GGGGGGMM", "GGGGGGMG"))).ok());
  EXPECT_TRUE(validate_shootout(Shootout{{true, true, true}, {false, false, false}}).ok());
  Status over = validate_shootout(Shootout{{true, true, true, true}, {false, false, false, false}});
  ASSERT_FALSE(over.ok());
  EXPECT_NE(over.message().find("kicks continue after the shoot-out was decided at home 3/3, away 0/3"),
            std::string::npos)
      << over.message();
  Status level = validate_shootout(Shootout{{true, true, true, true, true}, {true, true, true, true, true}});
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("not decided"), std::string::npos) << level.message();
  EXPECT_FALSE(validate_shootout(Shootout{{true}, {false, false}}).ok());
  EXPECT_FALSE(validate_shootout(Shootout{}).ok());
}

}  // namespace
}  // namespace legged::referee::tournament
