// The in-process match harness of `legged match-eval` (match_eval.h).
#include "launch/eval/match_eval.h"

#include <gtest/gtest.h>

#include "common/config/config_paths.h"

namespace legged::launch::eval {
namespace {

MatchEvalSetup short_match(const std::string& home, const std::string& away, uint64_t seed) {
  const std::string dir = config_dir();
  MatchEvalSetup s;
  s.field = *FieldModel::load(dir + "/field.yaml");
  s.robot = *RobotModel::load(dir + "/robot.yaml");
  s.rules = *referee::RulesDef::load(dir + "/rules/robocup2000.yaml");
  s.rules.half_s = 20.0;
  s.home = *TeamConfig::load(*team_config_path(dir, home));
  s.away = *TeamConfig::load(*team_config_path(dir, away));
  s.seed = seed;
  return s;
}

TEST(MatchEval, SameSeedSameMatch) {
  const MatchEvalSetup s = short_match("unsw", "simple", 3);
  const MatchOutcome a = play_match(s);
  const MatchOutcome b = play_match(s);
  EXPECT_EQ(a.home_goals, b.home_goals);
  EXPECT_EQ(a.away_goals, b.away_goals);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.home_possession, b.home_possession);
  EXPECT_EQ(a.home_kicks, b.home_kicks);
}

TEST(MatchEval, PlaysBothHalvesAndSomebodyReachesTheBall) {
  const MatchEvalSetup s = short_match("unsw", "simple", 3);
  int64_t progress_calls = 0;
  const MatchOutcome m = play_match(s, [&](int64_t) { ++progress_calls; });
  // Two halves of 500 clock ticks plus the READY/SET phases.
  EXPECT_GE(m.ticks, 1000);
  EXPECT_EQ(progress_calls, m.ticks / kProgressTicks);
  EXPECT_GT(m.home_possession + m.away_possession, 0.05);
  EXPECT_LE(m.home_possession + m.away_possession, 1.0);
}

TEST(MatchEval, SeriesSeedsDiffer) {
  EXPECT_NE(match_seed(1, 0), match_seed(1, 1));
  EXPECT_EQ(match_seed(1, 4), match_seed(1, 4));
}

}  // namespace
}  // namespace legged::launch::eval
