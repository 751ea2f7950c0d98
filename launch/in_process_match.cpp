#include "launch/in_process_match.h"

#include <chrono>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/cli/cli_support.h"
#include "engine/in_process_match.h"
#include "launch/command_configs.h"
#include "launch/match_result.h"
#include "launch/progress_line.h"
#include "robot/vision/default_colour_table.h"

namespace legged::launch {

namespace {

using Clock = std::chrono::steady_clock;

// robot --teamcomm of a team: its own flag, else --teamcomm.
bool teamcomm_on(const MatchOptions& o, TeamColour team) {
  const std::string& own = team == TeamColour::kRed ? o.teamcomm_home : o.teamcomm_away;
  return (own.empty() ? o.teamcomm : own) == "on";
}

Expected<engine::MatchDef> match_def(const MatchOptions& o, const std::string& referee_result) {
  engine::MatchDef d;
  auto configs = load_command_configs("match", o.config_dir, {{"--home", o.home}, {"--away", o.away}});
  if (!configs) return configs.status();
  d.field = configs->field;
  d.robot = configs->robot;
  d.rules = configs->rules;
  d.rules.half_s = o.half_s;
  if (o.manual) d.rules.auto_start = false;
  d.home = o.home;
  d.away = o.away;
  d.teams = {configs->teams[0], configs->teams[1]};
  d.teamcomm = {teamcomm_on(o, TeamColour::kRed), teamcomm_on(o, TeamColour::kBlue)};
  d.seed = o.seed;
  const auto camera = worldsim::parse_camera_mode(o.camera);
  if (!camera) return Status::Error("--camera: unknown mode '" + o.camera + "' (image or blobs)");
  d.camera = *camera;
  d.legs = o.legs == "on";
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  if (!table) return Status::Error("colour table: " + table.status().message());
  d.colour_table = *table;
  d.robot_distance = configs->robot_distance;
  d.result_path = referee_result;
  d.log_path = o.log_path;
  return d;
}

}  // namespace

Status check_in_process_options(const MatchOptions& o) {
  if (!o.kills.empty()) return Status::Error("--kill: an --in-process match has no processes to kill");
  if (!o.freezes.empty()) return Status::Error("--freeze: an --in-process match has no processes to stop");
  if (!o.chaos.empty()) return Status::Error("--chaos: an --in-process match has no processes to kill");
  if (o.manual && !o.in_process_orders) {
    return Status::Error("--manual: an --in-process match takes no operator commands");
  }
  if (o.realtime) return Status::Error("--realtime: an --in-process match runs as fast as it can");
  return Status::Ok();
}

int run_match_in_process(const MatchOptions& o, const std::string& home_display, const std::string& away_display,
                         const std::string& referee_result) {
  auto def = match_def(o, referee_result);
  if (!def) return cli::fail(def.status());

  const auto wall_start = Clock::now();
  const int64_t total_ticks = static_cast<int64_t>(2.0 * o.half_s / 0.04);
  int64_t shown = -1;
  engine::InProcessMatch match(std::move(*def));
  const auto progress = [&](const engine::TickView& v) {
    if (o.quiet || v.tick - shown < 250) return;
    shown = v.tick;
    const GameState& g = v.step->state;
    std::fprintf(stderr, "\rin-process: tick %lld (~%lld) | %s %d - %d %s   ", static_cast<long long>(v.tick),
                 static_cast<long long>(total_ticks), home_display.c_str(), g.teams[0].score, g.teams[1].score,
                 away_display.c_str());
  };
  auto summary = match.run(progress, o.in_process_orders);
  if (!o.quiet) std::fprintf(stderr, "\n");
  if (!summary) return cli::fail("match: " + summary.status().message(), cli::kExitFailed);
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();

  std::ifstream in(referee_result);
  const nlohmann::json referee = nlohmann::json::parse(in, nullptr, false);
  MatchFacts f;
  f.home = o.home;
  f.away = o.away;
  f.camera = o.camera;
  f.seed = o.seed;
  f.half_s = o.half_s;
  f.wall_s = wall_s;
  f.finished = summary->finished;
  if (!f.finished) f.aborted_reason = "the in-process match ended before the final whistle";
  nlohmann::json r = assemble_result(referee, f);
  r["domain"] = nullptr;
  r["engine"] = "in-process";
  if (Status s = write_file_atomically(o.result_path, r.dump(2) + "\n"); !s.ok()) return cli::fail(s, 1);
  std::printf("final: %s %d - %d %s  (%lld ticks, %.1f s wall, seed %llu, in-process)\n", home_display.c_str(),
              summary->score[0], summary->score[1], away_display.c_str(), static_cast<long long>(summary->ticks),
              wall_s, static_cast<unsigned long long>(o.seed));
  std::printf("result: %s\n", o.result_path.c_str());
  return f.finished ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace legged::launch
