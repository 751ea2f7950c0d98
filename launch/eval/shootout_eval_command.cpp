// `legged shootout-eval` (contract in shootout_eval_command.h).
#include "launch/eval/shootout_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <vector>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "launch/command_configs.h"
#include "launch/eval/shootout_eval.h"

namespace legged::launch {
namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

constexpr const char* kEmptyGoal = "none";
constexpr const char* kHeldPrefix = "held:";

bool is_held(const std::string& item) { return item.rfind(kHeldPrefix, 0) == 0; }

// The team of a --goalies item ("cmu" or "held:cmu"); not for "none".
std::string goalie_team_name(const std::string& item) {
  return is_held(item) ? item.substr(std::string(kHeldPrefix).size()) : item;
}

// The goalie an item names, with its team loaded (null for an empty goal).
eval::ShootoutGoalie make_goalie(const std::string& item, const TeamConfig* team) {
  eval::ShootoutGoalie goalie;
  if (!team) {
    goalie.label = "empty goal";
    return goalie;
  }
  goalie.label = is_held(item) ? "held " + goalie_team_name(item) : goalie_team_name(item);
  goalie.team = *team;
  goalie.plays = !is_held(item);
  return goalie;
}

}  // namespace

void add_shootout_eval_options(CLI::App& sub, ShootoutEvalOptions& o) {
  sub.description(
      "the penalty-kick table of the tournament's shoot-outs: goals each striker team scores in seeded\n"
      "kicks against each goalie (a goalie that plays, one held on its line, or an empty goal),\n"
      "simulated in one process with the real world and robot brains");
  sub.add_option("--strikers", o.strikers, "comma-separated team configs that kick (default: every team config)");
  sub.add_option("--goalies", o.goalies, "comma-separated goalies: <team>, held:<team> or none")
      ->capture_default_str();
  sub.add_option("--kicks", o.kicks, "kicks per striker and goalie")->check(CLI::Range(1, 1000))->capture_default_str();
  sub.add_option("--seed", o.seed, "match seed: kick k uses kick_seed(seed, home side, k)")->capture_default_str();
  sub.add_option("--duration", o.duration_s, "PLAYING seconds of one kick")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report, false);
}

int run_shootout_eval(ShootoutEvalOptions o) {
  if (o.kicks < 1 || o.kicks > 1000) {
    return cli::fail("shootout-eval: --kicks: " + std::to_string(o.kicks) + " is not in 1..1000");
  }
  if (!(o.duration_s >= 1.0 && o.duration_s <= 600.0)) {
    return cli::fail("shootout-eval: --duration: " + std::to_string(o.duration_s) + " s is not in 1..600");
  }
  const std::vector<std::string> striker_names =
      o.strikers.empty() ? known_team_names(config_dir(o.config_dir)) : split_list(o.strikers);
  if (striker_names.empty()) return cli::fail("shootout-eval: --strikers: no team given");
  const std::vector<std::string> goalie_items = split_list(o.goalies);
  if (goalie_items.empty()) return cli::fail("shootout-eval: --goalies: no goalie given");
  std::vector<TeamRequest> requests;
  for (const std::string& name : striker_names) requests.push_back({"--strikers", name});
  for (const std::string& item : goalie_items) {
    if (item != kEmptyGoal) requests.push_back({"--goalies", goalie_team_name(item)});
  }
  auto configs = load_command_configs("shootout-eval", o.config_dir, requests);
  if (!configs) return cli::fail(configs.status());

  eval::ShootoutEvalSetup setup;
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.robot_distance = configs->robot_distance;
  setup.kicks = o.kicks;
  setup.seed = o.seed;
  setup.kick_duration_s = o.duration_s;
  auto next_team = configs->teams.begin();
  setup.strikers.assign(next_team, next_team + static_cast<std::ptrdiff_t>(striker_names.size()));
  next_team += static_cast<std::ptrdiff_t>(striker_names.size());
  for (const std::string& item : goalie_items) {
    setup.goalies.push_back(make_goalie(item, item == kEmptyGoal ? nullptr : &*next_team++));
  }

  const auto start = std::chrono::steady_clock::now();  // for the report only, never a decision
  const auto cells = eval::evaluate_shootout_kicks(setup, [&](size_t s, size_t g) {
    std::fprintf(stderr, "shootout-eval: %s against %s (%zu/%zu)\n", setup.strikers[s].name.c_str(),
                 setup.goalies[g].label.c_str(), s * setup.goalies.size() + g + 1,
                 setup.strikers.size() * setup.goalies.size());
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("goals in %d kicks (seeds kick_seed(%llu, 0, 1..%d), %.0f s each)\n", o.kicks,
              static_cast<unsigned long long>(o.seed), o.kicks, o.duration_s);
  std::printf("%-12s", "striker");
  for (const auto& g : setup.goalies) std::printf("  %12s", g.label.c_str());
  std::printf("\n");
  for (size_t s = 0; s < setup.strikers.size(); ++s) {
    std::printf("%-12s", setup.strikers[s].name.c_str());
    for (size_t g = 0; g < setup.goalies.size(); ++g) std::printf("  %12d", cells[s * setup.goalies.size() + g].goals);
    std::printf("\n");
  }
  std::printf("%.1f s wall\n", wall_s);
  nlohmann::json j;
  j["kicks"] = o.kicks;
  j["seed"] = o.seed;
  j["duration_s"] = o.duration_s;
  j["strikers"] = striker_names;
  nlohmann::json goalies = nlohmann::json::array();
  for (const auto& g : setup.goalies) goalies.push_back(g.label);
  j["goalies"] = goalies;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : cells) {
    list.push_back({{"striker", c.striker},
                    {"goalie", c.goalie},
                    {"goals", c.goals},
                    {"kicks", c.kicks},
                    {"mean_kick_s", c.mean_kick_s}});
  }
  j["cells"] = list;
  j["wall_s"] = wall_s;
  return finish_report(TargetSheet{}, std::move(j), o.report);
}

}  // namespace legged::launch
