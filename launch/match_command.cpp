#include "launch/match_command.h"

#include <unistd.h>

#include <algorithm>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/matchlog/log_writer.h"
#include "launch/command_configs.h"
#include "launch/in_process_match.h"
#include "launch/child_processes.h"
#include "launch/fault_schedule.h"
#include "launch/match_driver.h"
#include "launch/match_monitor.h"
#include "launch/match_result.h"
#include "launch/restart_policy.h"
#include "launch/supervisor.h"
#include "launch/view/live_view.h"
#include "launch/view/static_files.h"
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
  sub.add_option("--log", o.log_path,
                 "match log: FILE.mcap (MCAP, zstd; Foxglove reads it) or FILE.jsonl (JSON lines): WorldTruth\n"
                 "every tick, GameState changes, events, each robot's belief 12.5 times a second (docs/logs.md)");
  sub.add_option("--domain", o.domain_id, "DDS domain id 0..232 (default: one picked for this match)");
  add_config_dir_option(sub, &o.config_dir);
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
  sub.add_option("--restart", o.restart,
                 "on-failure: a process that fails (exit code != 0, or a signal) before the final whistle is\n"
                 "started again (worldsim and referee with --resume from their journals, a robot as a\n"
                 "rebooted one); never: the match is aborted")
      ->capture_default_str();
  sub.add_option("--max-restarts", o.max_restarts,
                 "restarts per process per match; one more failure aborts the match")
      ->capture_default_str();
  sub.add_option("--fresh-starts", o.fresh_starts,
                 "a start that fails before tick 0 (not every process answered its handshake in time) stops\n"
                 "every process and starts the match again from nothing, at most this often (docs/reliability.md)")
      ->check(CLI::Range(0, 10))
      ->capture_default_str();
  sub.add_option("--restart-backoff-ms", o.restart_backoff_ms,
                 "wait before a restart, doubled for each further restart of the same process")
      ->capture_default_str();
  sub.add_option("--peer-timeout-s", o.peer_timeout_s,
                 "every process's longest wait for a silent peer mid-match (its --peer-timeout-s)")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  sub.add_option("--bin-dir", o.bin_dir, "run worldsim, referee and robot from here (default: beside legged)");
  sub.add_option("--kill", o.kills,
                 "fault: SIGKILL process NAME (worldsim, referee, red-1..3, blue-1..3) when the GameState\n"
                 "tick reaches TICK, e.g. --kill blue-2@1500; repeatable")
      ->type_name("NAME@TICK")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub.add_option("--freeze", o.freezes,
                 "fault: SIGSTOP process NAME at TICK, SIGCONT MS wall milliseconds later; repeatable")
      ->type_name("NAME@TICK:MS")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub.add_option("--chaos", o.chaos,
                 "faults: N kills (default 1) of processes and at ticks drawn from SEED over the match's span")
      ->type_name("SEED[:N]");
  dds::add_secure_options(sub, o.security);
  sub.add_option("--identity", o.identity, "with --secure: the launcher's own identity (operator or tournament)")
      ->check(CLI::IsMember({"operator", "tournament"}))
      ->capture_default_str();
  sub.add_flag("--keep-journals", o.keep_journals,
               "keep the world's and the referee's journals (<logs>/*.journal) after a finished match");
  sub.add_flag("--in-process", o.in_process,
               "play the same match in this one process with the lockstep engine (no DDS): same result,\n"
               "score, events and truth_hash as the eight processes, faster; no --kill/--freeze/--chaos/--manual");
  sub.add_flag("--view", o.view,
               "watch the match in the browser while it plays: serves the live view (docs/viewer.md) and\n"
               "prints its URL on stderr; the match never waits for the page (after the final whistle the\n"
               "launcher waits up to 5 s for every page to be sent the finished match)");
  view::add_view_serve_options(sub, o.view_serve);
  sub.add_flag("--manual", o.manual,
               "the referee starts in INITIAL and waits for commands (`legged ref --domain N state ready`)");
}

namespace {

Status validate(MatchOptions& o, std::string* home_display, std::string* away_display, RestartPolicy* policy,
                std::vector<Fault>* faults) {
  if (!(o.half_s > 0.0) || o.half_s > 86400.0) {
    return Status::Error("--half: " + std::to_string(o.half_s) + " must be a positive number of seconds (at most 86400)");
  }
  auto mode = parse_restart_mode(o.restart);
  if (!mode) return mode.status();
  *policy = RestartPolicy{*mode, o.max_restarts, o.restart_backoff_ms};
  if (Status s = check_restart_policy(*policy); !s.ok()) return s;
  auto schedule = fault_schedule(o.kills, o.freezes, o.chaos, o.half_s);
  if (!schedule) return schedule.status();
  *faults = *schedule;
  if (o.bin_dir.empty()) o.bin_dir = executable_dir();
  for (const char* b : {"worldsim", "referee", "robot"}) {
    const std::string path = o.bin_dir + "/" + b;
    if (access(path.c_str(), X_OK) != 0) return Status::Error("--bin-dir: " + path + ": not an executable");
  }
  if (o.domain_id != -1) {
    if (Status s = dds::check_domain_id(o.domain_id); !s.ok()) return s;
  }
  // Every config the processes will read is checked here, so a bad file is
  // reported once, as bad input, before anything starts.
  auto configs = load_command_configs("match", o.config_dir, {{"--home", o.home}, {"--away", o.away}});
  if (!configs) return configs.status();
  *home_display = configs->teams[0].display_name;
  *away_display = configs->teams[1].display_name;
  if (!std::filesystem::exists(o.dds_profile)) return Status::Error("--dds-profile: " + o.dds_profile + ": no such file");
  if (!o.log_path.empty()) {
    if (auto format = matchlog::log_format_of(o.log_path); !format) return format.status();
  }
  return Status::Ok();
}

std::vector<std::string> common_args(const MatchOptions& o) {
  std::vector<std::string> args{"--domain", std::to_string(o.domain_id), "--seed", std::to_string(o.seed),
                                "--config-dir", o.config_dir, "--dds-profile", o.dds_profile,
                                "--peer-timeout-s", std::to_string(o.peer_timeout_s)};
  if (o.security.secure) {
    for (const char* a : {"--secure", "--keys-dir"}) args.push_back(a);
    args.push_back(o.security.keys_dir);
  }
  return args;
}

// robot --teamcomm for a team: its own flag, else --teamcomm.
const std::string& team_teamcomm(const MatchOptions& o, TeamColour team) {
  const std::string& own = team == TeamColour::kRed ? o.teamcomm_home : o.teamcomm_away;
  return own.empty() ? o.teamcomm : own;
}

}  // namespace

std::vector<SupervisedProcess> match_processes(const MatchOptions& o, const std::string& referee_result,
                                               const std::string& logs_dir) {
  const std::string& bin = o.bin_dir;
  auto with = [&](std::vector<std::string> argv) {
    for (auto& a : common_args(o)) argv.push_back(a);
    return argv;
  };
  std::vector<SupervisedProcess> out;
  std::vector<std::string> world = with({bin + "/worldsim", "--camera", o.camera, "--tick-timeout-ms",
                                         std::to_string(o.tick_timeout_ms), "--timing-out",
                                         logs_dir + "/worldsim.timing.json", "--legs", o.legs, "--journal",
                                         logs_dir + "/worldsim.journal"});
  if (o.realtime) world.push_back("--realtime");
  out.push_back({"worldsim", "worldsim", world, {"--resume"}, logs_dir + "/worldsim.log", false, "", 0});
  std::vector<std::string> ref = with({bin + "/referee", "--home", o.home, "--away", o.away, "--half",
                                       std::to_string(o.half_s), "--result", referee_result, "--camera", o.camera,
                                       "--journal", logs_dir + "/referee.journal"});
  if (o.manual) ref.push_back("--manual");
  if (o.driver) ref.push_back("--gated");
  if (!o.log_path.empty()) {
    ref.push_back("--log");
    ref.push_back(o.log_path);
  }
  out.push_back({"referee", "referee", ref, {"--resume"}, logs_dir + "/referee.log", false, "", 0});
  for (int team = 0; team < 2; ++team) {
    for (int player = 1; player <= 3; ++player) {
      const RobotId id{static_cast<TeamColour>(team), player};
      std::vector<std::string> argv = with({bin + "/robot", "--team", team_colour_name(id.team), "--player",
                                            std::to_string(player), "--team-config", team == 0 ? o.home : o.away,
                                            "--teamcomm", team_teamcomm(o, id.team),
                                            "--timing-out", logs_dir + "/robot-" + id.name() + ".timing.json"});
      out.push_back({id.name(), "robot " + id.name(), argv, {}, logs_dir + "/robot-" + id.name() + ".log", true,
                     team_colour_name(id.team), player});
    }
  }
  return out;
}

namespace {

// How long the launcher waits after the final whistle for the view to send
// the finished match to every page.
constexpr milliseconds kViewFinalFrameWait{5000};

// Journals of the world and the referee (and anything they keep beside them).
void remove_journals(const std::string& logs_dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(logs_dir, ec)) {
    if (e.path().filename().string().find(".journal") != std::string::npos) std::filesystem::remove_all(e.path(), ec);
  }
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
  RestartPolicy policy;
  std::vector<Fault> faults;
  if (Status s = validate(o, &home_display, &away_display, &policy, &faults); !s.ok()) return cli::fail(s);
  auto identity = dds::parse_identity(o.identity);
  if (!identity) return cli::fail("--identity: " + identity.status().message());
  if (Status s = dds::configure_launcher_security(&o.security, o.config_dir, *identity); !s.ok()) return cli::fail(s);
  if (o.in_process) {
    if (Status s = check_in_process_options(o); !s.ok()) return cli::fail(s);
    if (o.view) return cli::fail("--view: the live view watches a match over DDS, not --in-process");
  }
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
  remove_journals(logs_dir);  // a previous match's must not be resumed
  if (o.in_process) return run_match_in_process(o, home_display, away_display, referee_result);

  if (o.manual) {
    // The operator needs the domain to drive the match.
    std::fprintf(stderr, "match: manual, on DDS domain %d: drive it with `legged ref --domain %d state ready` ...\n",
                 o.domain_id, o.domain_id);
  }
  std::unique_ptr<view::LiveView> live_view;
  if (o.view) {
    view::LiveViewDef def{o.domain_id, o.dds_profile, o.config_dir, view::default_web_dir(executable_dir()),
                          o.view_serve};
    auto started = view::LiveView::start(def);
    if (!started) return cli::fail(started.status());
    live_view = std::move(*started);
    std::fprintf(stderr, "match: watch it at %s\n", live_view->url().c_str());
  }
  const auto wall_start = Clock::now();
  MatchMonitor monitor(o.domain_id, o.dds_profile, home_display, away_display, 2.0 * o.half_s, !o.quiet);
  ChildProcesses procs;
  SupervisorOptions so;
  so.policy = policy;
  // Every process gives a silent peer peer_timeout_s; twice that and more
  // without a tick means no restart is going to help.
  so.stall_limit = std::chrono::seconds(2 * o.peer_timeout_s + 30);
  so.max_fresh_starts = o.fresh_starts;
  Supervisor sup(procs, monitor, so, match_processes(o, referee_result, logs_dir), faults, wall_start);

  bool interrupted = false;
  if (Status s = sup.start_all(); !s.ok()) {
    sup.abort(s.message(), "");
  }
  while (sup.state() == Supervisor::State::kPlaying) {
    if (dds::shutdown_requested()) {
      interrupted = true;
      break;
    }
    if (sup.step() != Supervisor::State::kPlaying) break;
    monitor.poll();
    if (o.driver) {
      o.driver->drive(sup);
    } else {
      std::this_thread::sleep_for(milliseconds(20));
    }
  }
  const bool referee_done = sup.state() == Supervisor::State::kRefereeDone;
  // A Ctrl-C on the terminal stops the referee too; its exit is then no final whistle.
  if (dds::shutdown_requested()) interrupted = true;
  bool stragglers = false;
  if (referee_done && !interrupted) {
    // The referee finished: the world and the robots end by themselves.
    if (!sup.finish(milliseconds(15000))) {
      monitor.finish_line();
      std::fprintf(stderr, "match: some processes did not end within 15 s of the final whistle; stopping them\n");
      stragglers = true;
    }
  }
  if (interrupted) sup.abort("interrupted", "");
  procs.stop_all();  // on SIGTERM the referee writes its "stopped" result
  monitor.poll();
  monitor.finish_line();
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (live_view && referee_done && !interrupted && !live_view->wait_final_frame_sent(kViewFinalFrameWait)) {
    std::fprintf(stderr, "match: the view could not send the final whistle to every page within %lld s\n",
                 static_cast<long long>(std::chrono::duration_cast<std::chrono::seconds>(kViewFinalFrameWait).count()));
  }

  std::ifstream in(referee_result);
  const nlohmann::json referee = nlohmann::json::parse(in, nullptr, false);
  in.close();
  MatchFacts f;
  f.home = o.home;
  f.away = o.away;
  f.camera = o.camera;
  f.seed = o.seed;
  f.half_s = o.half_s;
  f.domain = o.domain_id;
  f.secure = o.security.secure;
  f.wall_s = wall_s;
  f.policy = policy;
  if (monitor.seen_game()) f.latest_game = monitor.latest();
  f.events = monitor.events();
  f.processes = sup.processes();
  f.restarts = sup.restarts();
  f.fresh_starts = sup.fresh_starts();
  f.faults = sup.faults();
  f.timing = collect_timing(logs_dir);
  const bool referee_finished = !referee.is_discarded() && referee.value("status", "") == "finished";
  // The referee's "finished" is the final whistle, even with a Ctrl-C just after it.
  f.finished = referee_done && referee_finished;
  if (!f.finished) {
    if (interrupted) {
      f.aborted_reason = "interrupted";
    } else if (!referee_done) {
      f.aborted_reason = sup.aborted_reason();
      f.failed_process = sup.failed_process();
    } else {
      f.aborted_reason = referee.is_discarded()
                             ? "the referee ended without a readable result at " + referee_result
                             : "the referee ended before the final whistle (status " +
                                   referee.value("status", std::string("?")) + ")";
      f.failed_process = "referee";
    }
  }
  const nlohmann::json r = assemble_result(referee, f);
  if (Status s = write_file_atomically(o.result_path, r.dump(2) + "\n"); !s.ok()) return cli::fail(s, 1);

  const auto& score = r["score"];
  if (!f.finished) {
    std::printf("aborted: %s %d - %d %s at tick %lld (%.1f s wall, seed %llu)\n", home_display.c_str(),
                score[0].get<int>(), score[1].get<int>(), away_display.c_str(),
                static_cast<long long>(f.latest_game ? f.latest_game->tick : -1), wall_s,
                static_cast<unsigned long long>(o.seed));
    std::printf("result: %s\n", o.result_path.c_str());
    std::fflush(stdout);
    std::string why = "match: " + f.aborted_reason;
    if (!sup.failed_log_tail().empty()) why += "; " + sup.failed_log_tail();
    return cli::fail(why, cli::kExitFailed);
  }
  if (!o.keep_journals) remove_journals(logs_dir);
  std::printf("final: %s %d - %d %s  (%lld ticks, %.1f s wall, seed %llu)\n", home_display.c_str(),
              score[0].get<int>(), score[1].get<int>(), away_display.c_str(), r["ticks"].get<long long>(), wall_s,
              static_cast<unsigned long long>(o.seed));
  if (!f.restarts.empty()) std::printf("restarts: %zu (see the result's \"restarts\")\n", f.restarts.size());
  std::printf("result: %s\n", o.result_path.c_str());
  if (stragglers || !sup.all_ended_cleanly()) {
    return cli::fail("match: a process exited with an error (see " + o.result_path + ")", cli::kExitFailed);
  }
  return cli::kExitOk;
}

}  // namespace legged::launch
