// The in-process match harness of `legged match-eval` (match_eval.h).
#include "launch/eval/match_eval.h"

#include <gtest/gtest.h>

#include <array>
#include <set>

#include "common/config/config_paths.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::launch::eval {
namespace {

MatchEvalSetup short_match(const std::string& home, const std::string& away, uint64_t seed) {
  const std::string dir = config_dir();
  MatchEvalSetup s;
  s.field = *FieldModel::load(dir + "/field.yaml");
  s.robot = *RobotModel::load(dir + "/robot.yaml");
  s.robot_distance = robot::testing::committed_robot_distance();
  s.rules = *referee::RulesDef::load(dir + "/rules/robocup2000.yaml");
  s.rules.half_s = 20.0;
  s.home = *TeamConfig::load(*team_config_path(dir, home));
  s.away = *TeamConfig::load(*team_config_path(dir, away));
  s.seed = seed;
  return s;
}

TEST(MatchEval, SameSeedSameMatch) {
  const MatchEvalSetup s = short_match("unsw", "simple", 3);
  const auto played_a = play_match(s), played_b = play_match(s);
  ASSERT_TRUE(played_a.ok() && played_b.ok()) << played_a.status().message();
  const MatchOutcome& a = *played_a;
  const MatchOutcome& b = *played_b;
  EXPECT_EQ(a.home.goals, b.home.goals);
  EXPECT_EQ(a.away.goals, b.away.goals);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.home.possession, b.home.possession);
  EXPECT_EQ(a.home.kicks, b.home.kicks);
}

TEST(MatchEval, PlaysBothHalvesAndSomebodyReachesTheBall) {
  const MatchEvalSetup s = short_match("unsw", "simple", 3);
  int64_t progress_calls = 0;
  const auto played = play_match(s, [&](int64_t) { ++progress_calls; });
  ASSERT_TRUE(played.ok()) << played.status().message();
  const MatchOutcome& m = *played;
  // Two halves of 500 clock ticks plus the READY/SET phases.
  EXPECT_GE(m.ticks, 1000);
  EXPECT_EQ(progress_calls, m.ticks / kProgressTicks);
  EXPECT_GT(m.home.possession + m.away.possession, 0.05);
  EXPECT_LE(m.home.possession + m.away.possession, 1.0);
}

TEST(MatchEval, GoalsByHalfAddUpToTheScoreAndUnseenBallsAreInView) {
  MatchEvalSetup s = short_match("unsw", "simple", 6);  // 2-1: goals for both sides
  s.rules.half_s = 90.0;
  // The goal events, split at the referee's "second_half" event.
  std::array<std::array<int, 2>, 2> goals_seen{};  // [red, blue][half]
  int half = 0;
  const auto played = play_match(s, {}, [&](const referee::GameEvent& e) {
    if (e.type == RefereeEventType::kSecondHalf) half = 1;
    if (e.type == RefereeEventType::kGoal && e.team) ++goals_seen[*e.team == TeamColour::kRed ? 0 : 1][half];
  });
  ASSERT_TRUE(played.ok()) << played.status().message();
  const MatchOutcome& m = *played;
  ASSERT_GT(m.home.goals + m.away.goals, 0);  // else the sums below say nothing
  EXPECT_EQ(m.home.goals_by_half, goals_seen[0]);
  EXPECT_EQ(m.away.goals_by_half, goals_seen[1]);
  EXPECT_EQ(m.home.goals_by_half[0] + m.home.goals_by_half[1], m.home.goals);
  EXPECT_EQ(m.away.goals_by_half[0] + m.away.goals_by_half[1], m.away.goals);
  // In view: some robot-ticks of each side, at most all of them; unseen:
  // recognition refuses a ball in view far less than half the time.
  for (const SideOutcome* side : {&m.home, &m.away}) {
    EXPECT_GT(side->ball_in_view_ticks, 0);
    EXPECT_LE(side->ball_in_view_ticks, m.ticks * kPlayersPerTeam);
    EXPECT_LT(side->ball_unseen_ticks, side->ball_in_view_ticks / 2);
  }
}

TEST(MatchEval, SwappedSidesSwapsTeamsAndEveryPerSideResult) {
  MatchEvalSetup s = short_match("unsw", "simple", 3);
  s.teamcomm_home = true;
  s.teamcomm_away = false;
  const MatchEvalSetup t = swapped_sides(s);
  EXPECT_EQ(t.home.name, s.away.name);
  EXPECT_EQ(t.away.name, s.home.name);
  EXPECT_FALSE(t.teamcomm_home);
  EXPECT_TRUE(t.teamcomm_away);
  EXPECT_EQ(t.seed, s.seed);

  MatchOutcome o;
  o.home.goals = 1, o.away.goals = 2, o.ticks = 7;
  o.home.possession = 0.25, o.away.possession = 0.5;
  o.home.kicks = 3, o.away.kicks = 4, o.home.penalties = 5, o.away.penalties = 6;
  o.home.refused_reports = 8, o.away.refused_reports = 9;
  o.home.goals_by_half = {1, 0}, o.away.goals_by_half = {0, 2};
  o.home.ball_in_view_ticks = 10, o.away.ball_in_view_ticks = 11;
  o.home.ball_unseen_ticks = 12, o.away.ball_unseen_ticks = 13;
  o.home.skills["a"] = 14, o.away.skills["b"] = 15;
  const MatchOutcome p = swapped_sides(o);
  EXPECT_EQ(p.home.goals, 2);
  EXPECT_EQ(p.away.goals, 1);
  EXPECT_EQ(p.ticks, 7);
  EXPECT_EQ(p.home.possession, 0.5);
  EXPECT_EQ(p.away.possession, 0.25);
  EXPECT_EQ(p.home.kicks, 4);
  EXPECT_EQ(p.away.kicks, 3);
  EXPECT_EQ(p.home.penalties, 6);
  EXPECT_EQ(p.away.penalties, 5);
  EXPECT_EQ(p.home.refused_reports, 9);
  EXPECT_EQ(p.away.refused_reports, 8);
  EXPECT_EQ(p.home.goals_by_half, (std::array<int, 2>{0, 2}));
  EXPECT_EQ(p.away.goals_by_half, (std::array<int, 2>{1, 0}));
  EXPECT_EQ(p.home.ball_in_view_ticks, 11);
  EXPECT_EQ(p.away.ball_in_view_ticks, 10);
  EXPECT_EQ(p.home.ball_unseen_ticks, 13);
  EXPECT_EQ(p.away.ball_unseen_ticks, 12);
  EXPECT_EQ(p.home.skills.count("b"), 1u);
  EXPECT_EQ(p.away.skills.count("a"), 1u);
}

TEST(MatchEval, SeriesSeedsDifferByMatchAndBySeries) {
  std::set<uint64_t> seen;
  for (int i = 0; i < 200; ++i) seen.insert(match_seed(1, i));
  EXPECT_EQ(seen.size(), 200u);
  EXPECT_NE(match_seed(1, 0), match_seed(2, 0));
  EXPECT_NE(match_seed(1, 0), 1u);  // derived, not the series seed itself
}

}  // namespace
}  // namespace legged::launch::eval
