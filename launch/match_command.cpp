#include "launch/match_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/config/team_config.h"
#include "common/field/field_model.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "launch/child_processes.h"
#include "launch/match_monitor.h"
#include "referee/rules/referee_core.h"

namespace legged::launch {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

void add_match_options(CLI::App& sub, MatchOptions& o) {
  sub.add_option("--home", o.home, "home team config (plays red)")->capture_default_str();
  sub.add_option("--away", o.away, "away team config (plays blue)")->capture_default_str();
  sub.add_option("--half", o.half_s, "half length in simulated seconds")->capture_default_str();
  sub.add_option("--seed", o.seed, "match seed: same seed and configs, same match")->capture_default_str();
  sub.add_option("--camera", o.camera,
                 "camera mode: image (each robot gets its YUV image and runs the whole vision) or\n"
                 "blobs (fast, synthesised blobs)")
      ->check(CLI::IsMember({"image", "blobs"}))
      ->capture_default_str();
  sub.add_flag("--realtime", o.realtime, "play at the speed of the clock (40 ms per tick)");
  sub.add_option("--legs", o.legs,
                 "worldsim --legs: on (bodies moved by their legs; teams on walk.motion pwalk) or off\n"
                 "(bodies follow the walk request; teams on walk.motion thin)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub.add_option("--result", o.result_path, "result JSON (default results/match-<home>-<away>-seed<N>.json)");
  sub.add_option("--log", o.log_path, "record WorldTruth every tick and GameState changes as JSON lines");
  sub.add_option("--domain", o.domain_id, "DDS domain id 0..232 (default: one picked for this match)");
  sub.add_option("--config-dir", o.config_dir, "configs/ directory (default: the source tree's)");
  sub.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  sub.add_option("--tick-timeout-ms", o.tick_timeout_ms, "world's longest wait for one robot's command")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  for (auto [flag, value, what] : {std::tuple{"--teamcomm", &o.teamcomm, "both teams"},
                                   std::tuple{"--teamcomm-home", &o.teamcomm_home, "the home team (default: --teamcomm)"},
                                   std::tuple{"--teamcomm-away", &o.teamcomm_away, "the away team (default: --teamcomm)"}}) {
    auto* opt = sub.add_option(flag, *value, std::string("team messages (docs/teamcomm.md) for ") + what + ": on or off")
                    ->check(CLI::IsMember({"on", "off"}));
    if (value == &o.teamcomm) opt->capture_default_str();
  }
  sub.add_flag("--quiet", o.quiet, "no progress line");
  sub.add_flag("--manual", o.manual,
               "the referee starts in INITIAL and waits for commands (`legged ref --domain N state ready`)");
}

namespace {

Status validate(MatchOptions& o, std::string* home_display, std::string* away_display) {
  if (!(o.half_s > 0.0) || o.half_s > 86400.0) {
    return Status::Error("--half: " + std::to_string(o.half_s) + " must be a positive number of seconds (at most 86400)");
  }
  if (o.domain_id != -1) {
    if (Status s = dds::check_domain_id(o.domain_id); !s.ok()) return s;
  }
  for (auto [name, display, flag] : {std::tuple{&o.home, home_display, "--home"}, std::tuple{&o.away, away_display, "--away"}}) {
    auto path = team_config_path(o.config_dir, *name);
    if (!path) return Status::Error(std::string(flag) + ": " + path.status().message());
    auto team = TeamConfig::load(*path);
    if (!team) return team.status();
    *display = team->display_name;
  }
  // Every config the processes will read is checked here, so a bad file is
  // reported once, as bad input, before anything starts.
  if (auto field = FieldModel::load(o.config_dir + "/field.yaml"); !field) return field.status();
  if (auto robot = RobotModel::load(o.config_dir + "/robot.yaml"); !robot) return robot.status();
  if (auto rules = referee::RulesDef::load(o.config_dir + "/rules/robocup2000.yaml"); !rules) return rules.status();
  if (!std::filesystem::exists(o.dds_profile)) return Status::Error("--dds-profile: " + o.dds_profile + ": no such file");
  return Status::Ok();
}

std::vector<std::string> common_args(const MatchOptions& o) {
  return {"--domain", std::to_string(o.domain_id), "--seed", std::to_string(o.seed), "--config-dir", o.config_dir,
          "--dds-profile", o.dds_profile};
}

// robot --teamcomm for a team: its own flag, else --teamcomm.
const std::string& team_teamcomm(const MatchOptions& o, TeamColour team) {
  const std::string& own = team == TeamColour::kRed ? o.teamcomm_home : o.teamcomm_away;
  return own.empty() ? o.teamcomm : own;
}

Status start_processes(const MatchOptions& o, const std::string& referee_result, const std::string& logs_dir,
                       ChildProcesses* procs) {
  const std::string bin = executable_dir();
  auto with = [&](std::vector<std::string> argv) {
    for (auto& a : common_args(o)) argv.push_back(a);
    return argv;
  };
  std::vector<std::string> world = with({bin + "/worldsim", "--camera", o.camera, "--tick-timeout-ms",
                                         std::to_string(o.tick_timeout_ms), "--timing-out",
                                         logs_dir + "/worldsim.timing.json", "--legs", o.legs});
  if (o.realtime) world.push_back("--realtime");
  if (Status s = procs->spawn("worldsim", world, logs_dir + "/worldsim.log"); !s.ok()) return s;
  std::vector<std::string> ref = with({bin + "/referee", "--home", o.home, "--away", o.away, "--half",
                                       std::to_string(o.half_s), "--result", referee_result, "--camera", o.camera});
  if (o.manual) ref.push_back("--manual");
  if (!o.log_path.empty()) {
    ref.push_back("--log");
    ref.push_back(o.log_path);
  }
  if (Status s = procs->spawn("referee", ref, logs_dir + "/referee.log"); !s.ok()) return s;
  for (int team = 0; team < 2; ++team) {
    for (int player = 1; player <= 3; ++player) {
      const RobotId id{static_cast<TeamColour>(team), player};
      std::vector<std::string> argv = with({bin + "/robot", "--team", team_colour_name(id.team), "--player",
                                            std::to_string(player), "--team-config", team == 0 ? o.home : o.away,
                                            "--teamcomm", team_teamcomm(o, id.team),
                                            "--timing-out", logs_dir + "/robot-" + id.name() + ".timing.json"});
      if (Status s = procs->spawn("robot " + id.name(), argv, logs_dir + "/robot-" + id.name() + ".log"); !s.ok()) {
        return s;
      }
    }
  }
  return Status::Ok();
}

std::string tail_of(const std::string& path, size_t max_lines) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > max_lines) lines.erase(lines.begin());
  }
  std::string out;
  for (const auto& l : lines) out += "    " + l + "\n";
  return out;
}

// The world's per-tick split and each robot's mean brain cycle, from the
// files the processes wrote at the end.
nlohmann::json collect_timing(const std::string& logs_dir) {
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in, nullptr, false);
  };
  nlohmann::json timing = read(logs_dir + "/worldsim.timing.json");
  if (timing.is_discarded()) timing = nlohmann::json::object();
  nlohmann::json robots = nlohmann::json::array();
  for (int id = 0; id < kMaxRobots; ++id) {
    const nlohmann::json t = read(logs_dir + "/robot-" + RobotId::from_wire(id)->name() + ".timing.json");
    robots.push_back(t.is_discarded() ? nlohmann::json() : nlohmann::json(t.value("brain_us_per_cycle", 0.0)));
  }
  timing["robot_brain_us_per_cycle"] = robots;
  return timing;
}

}  // namespace

int run_match(MatchOptions o) {
  dds::install_shutdown_handlers();
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  std::string home_display, away_display;
  if (Status s = validate(o, &home_display, &away_display); !s.ok()) return cli::fail(s);
  if (o.domain_id == -1) o.domain_id = 1 + static_cast<int>(getpid() % 200);
  if (o.result_path.empty()) {
    o.result_path = "results/match-" + o.home + "-" + o.away + "-seed" + std::to_string(o.seed) + ".json";
  }
  const std::filesystem::path result(o.result_path);
  const std::string logs_dir = (result.parent_path() / (result.stem().string() + ".logs")).string();
  std::error_code ec;
  std::filesystem::create_directories(logs_dir, ec);
  if (ec) return cli::fail("--result: cannot create " + logs_dir + ": " + ec.message());
  const std::string referee_result = logs_dir + "/referee-result.json";
  std::filesystem::remove(referee_result, ec);

  if (o.manual) {
    // The operator needs the domain to drive the match.
    std::fprintf(stderr, "match: manual, on DDS domain %d: drive it with `legged ref --domain %d state ready` ...\n",
                 o.domain_id, o.domain_id);
  }
  const auto wall_start = Clock::now();
  ChildProcesses procs;
  if (Status s = start_processes(o, referee_result, logs_dir, &procs); !s.ok()) return cli::fail(s, cli::kExitFailed);
  MatchMonitor monitor(o.domain_id, o.dds_profile, home_display, away_display, 2.0 * o.half_s, !o.quiet);

  std::string failure;
  bool referee_done = false;
  while (!referee_done && failure.empty()) {
    if (dds::shutdown_requested()) {
      failure = "interrupted";
      break;
    }
    for (const ChildProcess& c : procs.poll()) {
      if (c.name == "referee" && c.exit_code == 0) {
        referee_done = true;
      } else if (c.exit_code != 0) {
        failure = c.name + " exited with code " + std::to_string(c.exit_code) + " before the match finished";
        failure += "; the end of its log " + c.log_path + ":\n" + tail_of(c.log_path, 8);
      }
    }
    monitor.poll();
    std::this_thread::sleep_for(milliseconds(20));
  }
  monitor.finish_line();
  if (!failure.empty()) {
    procs.stop_all();
    return cli::fail("match: " + failure, cli::kExitFailed);
  }
  // The referee finished: the world and the robots end by themselves.
  if (!procs.wait_all(milliseconds(15000))) {
    std::fprintf(stderr, "match: some processes did not end within 15 s of the final whistle; stopping them\n");
    procs.stop_all();
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();

  std::ifstream in(referee_result);
  nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded()) return cli::fail("match: the referee wrote no readable result at " + referee_result, 1);
  nlohmann::json processes = nlohmann::json::array();
  bool all_ok = true;
  for (const auto& c : procs.children()) {
    processes.push_back({{"name", c.name}, {"pid", c.pid}, {"exit_code", c.exit_code}});
    all_ok = all_ok && c.exit_code == 0;
  }
  r["processes"] = processes;
  r["timing"] = collect_timing(logs_dir);
  r["wall_s"] = wall_s;
  r["domain"] = o.domain_id;
  std::ofstream out(o.result_path);
  out << r.dump(2) << '\n';
  if (!out) return cli::fail("--result: cannot write " + o.result_path, cli::kExitFailed);

  const auto& score = r["score"];
  std::printf("final: %s %d - %d %s  (%lld ticks, %.1f s wall, seed %llu)\n", home_display.c_str(),
              score[0].get<int>(), score[1].get<int>(), away_display.c_str(), r["ticks"].get<long long>(), wall_s,
              static_cast<unsigned long long>(o.seed));
  std::printf("result: %s\n", o.result_path.c_str());
  if (!all_ok) return cli::fail("match: a process exited with an error (see " + o.result_path + ")", cli::kExitFailed);
  return r["status"] == "finished" ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace legged::launch
