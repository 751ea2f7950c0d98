// The penalty-kick table of `legged shootout-eval` (shootout_eval.h,
// shootout_eval_command.h).
#include "launch/eval/shootout_eval.h"

#include <gtest/gtest.h>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "launch/eval/shootout_eval_command.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::launch::eval {
namespace {

TeamConfig team(const std::string& name) { return *TeamConfig::load(*team_config_path(config_dir(), name)); }

ShootoutEvalSetup small_setup() {
  const std::string dir = config_dir();
  ShootoutEvalSetup s;
  s.field = *FieldModel::load(dir + "/field.yaml");
  s.robot = *RobotModel::load(dir + "/robot.yaml");
  s.robot_distance = robot::testing::committed_robot_distance();
  s.strikers = {team("unsw")};
  s.goalies = {{"cmu", team("cmu"), true}, {"held cmu", team("cmu"), false}, {"empty goal", std::nullopt, true}};
  s.kicks = 3;
  s.seed = 7;
  return s;
}

// The table's cell for a striker against a playing goalie counts the
// kicks a tournament's shoot-out between the two teams plays for its home
// side: the whole shoot-out (its rules, its stopping, its kick seeds) is
// played by simulate_shootout, the path the tournament takes, and the cell
// of as many kicks as its home side took must have its home goals.
TEST(ShootoutEval, ACellCountsWhatTheTournamentsShootoutScores) {
  const ShootoutEvalSetup base = small_setup();
  for (const char* away : {"cmu", "essex"}) {
    ShootoutSetup match;
    match.field = base.field;
    match.robot = base.robot;
    match.robot_distance = base.robot_distance;
    match.home = team("unsw");
    match.away = team(away);
    match.match_seed = 7;
    const auto shootout = simulate_shootout(match);
    ASSERT_TRUE(shootout.ok()) << shootout.status().message();

    ShootoutEvalSetup s = base;
    s.goalies = {{away, team(away), true}};
    s.kicks = static_cast<int>(shootout->home_kicks.size());
    const auto cells = evaluate_shootout_kicks(s);
    ASSERT_EQ(cells.size(), 1u);
    EXPECT_EQ(cells[0].striker, "unsw");
    EXPECT_EQ(cells[0].goalie, away);
    EXPECT_EQ(cells[0].kicks, s.kicks);
    EXPECT_EQ(cells[0].goals, shootout->home_goals()) << "against " << away << " in " << s.kicks << " kicks";
    EXPECT_GT(cells[0].mean_kick_s, 0.0);
    EXPECT_LE(cells[0].mean_kick_s, s.kick_duration_s);
  }
}

// An empty goal concedes at least as many of the same kicks as a goalie.
TEST(ShootoutEval, NoGoalieConcedesAtLeastWhatAGoalieDoes) {
  const ShootoutEvalSetup s = small_setup();
  const auto cells = evaluate_shootout_kicks(s);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[2].goalie, "empty goal");
  EXPECT_GE(cells[2].goals, cells[0].goals);
  EXPECT_GE(cells[2].goals, cells[1].goals);
}

TEST(ShootoutEval, ProgressNamesEveryCellInOrder) {
  ShootoutEvalSetup s = small_setup();
  s.kicks = 1;
  std::vector<std::pair<size_t, size_t>> seen;
  evaluate_shootout_kicks(s, [&](size_t striker, size_t goalie) { seen.emplace_back(striker, goalie); });
  EXPECT_EQ(seen, (std::vector<std::pair<size_t, size_t>>{{0, 0}, {0, 1}, {0, 2}}));
}

int run_with(const ShootoutEvalOptions& o, std::string* err) {
  ::testing::internal::CaptureStderr();
  const int code = run_shootout_eval(o);
  *err = ::testing::internal::GetCapturedStderr();
  return code;
}

TEST(ShootoutEvalCommand, UnknownTeamsAreRefusedNamingTheOption) {
  ShootoutEvalOptions o;
  o.strikers = "unsw,nosuchteam";
  std::string err;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: shootout-eval: --strikers: ", 0), 0u) << err;
  o.strikers = "unsw";
  o.goalies = "held:nosuchteam";
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: shootout-eval: --goalies: ", 0), 0u) << err;
}

TEST(ShootoutEvalCommand, EmptyListsAndBadNumbersAreRefused) {
  ShootoutEvalOptions o;
  o.strikers = "unsw";
  o.goalies = ",";
  std::string err;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: shootout-eval: --goalies: ", 0), 0u) << err;
  o.goalies = "none";
  o.kicks = 0;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: shootout-eval: --kicks: ", 0), 0u) << err;
  o.kicks = 1;
  o.duration_s = 0.0;
  EXPECT_EQ(run_with(o, &err), cli::kExitBadInput);
  EXPECT_EQ(err.rfind("error: shootout-eval: --duration: ", 0), 0u) << err;
}

}  // namespace
}  // namespace legged::launch::eval
