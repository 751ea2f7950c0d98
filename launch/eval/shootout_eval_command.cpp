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
#include "launch/eval/shootout_eval.h"
#include "robot/perception/robots/robot_distance_file.h"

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

Expected<TeamConfig> load_team(const std::string& dir, const std::string& option, const std::string& name) {
  auto path = team_config_path(dir, name);
  if (!path) return Status::Error("shootout-eval: " + option + ": " + path.status().message());
  return TeamConfig::load(*path);
}

Expected<eval::ShootoutGoalie> parse_goalie(const std::string& dir, const std::string& item) {
  eval::ShootoutGoalie goalie;
  if (item == "none") {
    goalie.label = "empty goal";
    return goalie;
  }
  const std::string held_prefix = "held:";
  const bool held = item.rfind(held_prefix, 0) == 0;
  const std::string name = held ? item.substr(held_prefix.size()) : item;
  auto team = load_team(dir, "--goalies", name);
  if (!team) return team.status();
  goalie.label = held ? "held " + name : name;
  goalie.team = *team;
  goalie.plays = !held;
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
  sub.add_option("--config-dir", o.config_dir, "configs/ directory (default: the source tree's)");
  sub.add_flag("--json", o.json, "print one JSON object as the last line of stdout");
}

int run_shootout_eval(ShootoutEvalOptions o) {
  if (o.kicks < 1 || o.kicks > 1000) {
    return cli::fail("shootout-eval: --kicks: " + std::to_string(o.kicks) + " is not in 1..1000");
  }
  if (!(o.duration_s >= 1.0 && o.duration_s <= 600.0)) {
    return cli::fail("shootout-eval: --duration: " + std::to_string(o.duration_s) + " s is not in 1..600");
  }
  o.config_dir = config_dir(o.config_dir);
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return cli::fail(field.status());
  auto robot = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!robot) return cli::fail(robot.status());

  eval::ShootoutEvalSetup setup;
  setup.field = *field;
  setup.robot = *robot;
  auto robot_distance = robot::load_robot_distance(robot::robot_distance_path(o.config_dir));
  if (!robot_distance) return cli::fail(robot_distance.status());
  setup.robot_distance = *robot_distance;
  setup.kicks = o.kicks;
  setup.seed = o.seed;
  setup.kick_duration_s = o.duration_s;
  const std::vector<std::string> striker_names =
      o.strikers.empty() ? known_team_names(o.config_dir) : split_list(o.strikers);
  if (striker_names.empty()) return cli::fail("shootout-eval: --strikers: no team given");
  for (const std::string& name : striker_names) {
    auto team = load_team(o.config_dir, "--strikers", name);
    if (!team) return cli::fail(team.status());
    setup.strikers.push_back(*team);
  }
  const std::vector<std::string> goalie_items = split_list(o.goalies);
  if (goalie_items.empty()) return cli::fail("shootout-eval: --goalies: no goalie given");
  for (const std::string& item : goalie_items) {
    auto goalie = parse_goalie(o.config_dir, item);
    if (!goalie) return cli::fail(goalie.status());
    setup.goalies.push_back(*goalie);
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
  if (o.json) {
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
    std::printf("%s\n", j.dump().c_str());
  }
  return cli::kExitOk;
}

}  // namespace legged::launch
