// The penalty-kick table of `legged shootout-eval` (shootout_eval.h,
// shootout_eval_command.h).
#include "launch/eval/shootout_eval.h"

#include <gtest/gtest.h>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "launch/eval/shootout_eval_command.h"

namespace legged::launch::eval {
namespace {

TeamConfig team(const std::string& name) { return *TeamConfig::load(*team_config_path(config_dir(), name)); }

ShootoutEvalSetup small_setup() {
  const std::string dir = config_dir();
  ShootoutEvalSetup s;
  s.field = *FieldModel::load(dir + "/field.yaml");
  s.robot = *RobotModel::load(dir + "/robot.yaml");
  s.strikers = {team("unsw")};
  s.goalies = {{"cmu", team("cmu"), true}, {"held cmu", team("cmu"), false}, {"empty goal", std::nullopt, true}};
  s.kicks = 3;
  s.seed = 7;
  return s;
}

TEST(ShootoutEval, EachCellCountsTheTournamentsOwnKicks) {
  const ShootoutEvalSetup s = small_setup();
  const auto cells = evaluate_shootout_kicks(s);
  ASSERT_EQ(cells.size(), 3u);
  for (size_t g = 0; g < cells.size(); ++g) {
    EXPECT_EQ(cells[g].striker, "unsw");
    EXPECT_EQ(cells[g].goalie, s.goalies[g].label);
    EXPECT_EQ(cells[g].kicks, 3);
    // The same kicks a shoot-out with match seed 7 plays for its home side.
    int goals = 0;
    int64_t ticks = 0;
    for (int k = 1; k <= s.kicks; ++k) {
      KickSetup kick{s.field, s.robot, s.strikers[0], s.goalies[g].team, kick_seed(7, 0, k), s.kick_duration_s};
      kick.goalie_plays = s.goalies[g].plays;
      const KickOutcome outcome = simulate_kick(kick);
      goals += outcome.goal ? 1 : 0;
      ticks += outcome.ticks;
    }
    EXPECT_EQ(cells[g].goals, goals) << cells[g].goalie;
    EXPECT_NEAR(cells[g].mean_kick_s, ticks * 0.040 / s.kicks, 1e-9) << cells[g].goalie;  // 40 ms ticks
  }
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
