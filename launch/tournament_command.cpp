#include "launch/tournament_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/config/team_config.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/field/field_model.h"
#include "launch/child_processes.h"
#include "launch/restart_policy.h"
#include "launch/tournament/shootout_kick.h"
#include "launch/tournament/tournament_progress.h"
#include "referee/tournament/render.h"
#include "referee/tournament/tournament.h"
#include "referee/tournament/tournament_json.h"

namespace legged::launch {

namespace tour = referee::tournament;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

CLI::App* add_tournament_command(CLI::App& app, TournamentOptions& o) {
  CLI::App* sub = app.add_subcommand(
      "tournament", "play a whole tournament: the draw, the pools, the knockout, every match over DDS");
  sub->add_option("tournament", o.tournament_path, "tournament config (default configs/tournaments/robocup2000.yaml)");
  sub->add_option("--jobs", o.jobs, "matches played at once (each is 8 processes)")->capture_default_str();
  sub->add_option_function<double>(
      "--half", [&o](const double& v) { o.half_s = v; }, "half length in simulated seconds (default: the config's)");
  sub->add_option_function<uint64_t>(
      "--seed", [&o](const uint64_t& v) { o.seed = v; },
      "tournament seed: the draw and every match seed (default: the config's)");
  sub->add_option("--out", o.out_dir, "output directory (default results/tournament-<name>-seed<N>/)");
  sub->add_flag("--resume", o.resume, "continue from --out's state.json; finished matches are not replayed");
  sub->add_option("--domain-base", o.domain_base,
                  "first DDS domain id; match slots use domain-base .. domain-base+jobs-1 (default: from the pid)");
  sub->add_option("--config-dir", o.config_dir, "configs/ directory (default: the source tree's)");
  sub->add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  sub->add_option("--kick-s", o.kick_s, "simulated seconds of one penalty kick")->capture_default_str();
  sub->add_flag("--quiet", o.quiet, "no progress on stderr");
  sub->add_option("--match-tries", o.match_tries,
                  "plays of a match that ends aborted (from its seed) before the tournament gives up")
      ->capture_default_str();
  sub->add_option("--restart", o.restart, "each match's `legged match --restart`: on-failure or never")
      ->capture_default_str();
  sub->add_option("--max-restarts", o.max_restarts, "each match's `legged match --max-restarts`")
      ->capture_default_str();
  dds::add_secure_options(*sub, o.security);
  sub->add_option("--bin-dir", o.bin_dir, "each match's `legged match --bin-dir` (default: beside legged)");
  return sub;
}

namespace {

constexpr int kMaxJobs = 16;
constexpr int kMaxDomain = 232;
constexpr int kMaxMatchTries = 10;

struct Context {
  TournamentOptions o;
  std::string out;  // output directory
  std::string state_path;
  FieldModel field;
  RobotModel robot;
  std::map<std::string, TeamConfig> teams;
  int domain_base = 0;
};

Status write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) return Status::Error("--out: cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return Status::Error("--out: cannot write " + path + ": " + ec.message());
  return Status::Ok();
}

Status save_state(const Context& c, const tour::Tournament& t) {
  const std::pair<std::string, std::string> files[] = {
      {c.state_path, tour::to_json(t).dump(2) + "\n"},
      {c.out + "/pools.md", tour::pool_tables_markdown(t)},
      {c.out + "/pools.json", tour::pool_tables_json(t).dump(2) + "\n"},
      {c.out + "/bracket.md", tour::bracket_markdown(t)},
      {c.out + "/bracket.json", tour::bracket_json(t).dump(2) + "\n"},
      {c.out + "/report.md", tour::report_markdown(t)},
  };
  for (const auto& [path, text] : files) {
    if (Status s = write_file(path, text); !s.ok()) return s;
  }
  return Status::Ok();
}

std::string match_path(const Context& c, const std::string& id, const char* ext) {
  return c.out + "/matches/" + id + ext;
}

std::string result_line(const tour::Fixture& f, const tour::MatchResult& r) {
  return f.id + "  " + f.home + " " + tour::score_text(r) + " " + f.away;
}

Status validate(Context* c, tour::TournamentDef* def) {
  TournamentOptions& o = c->o;
  if (o.match_tries < 1 || o.match_tries > kMaxMatchTries) {
    return Status::Error("--match-tries: " + std::to_string(o.match_tries) + " must be 1.." +
                         std::to_string(kMaxMatchTries));
  }
  if (auto mode = parse_restart_mode(o.restart); !mode) return mode.status();
  if (Status s = check_restart_policy({RestartMode::kOnFailure, o.max_restarts, 100}); !s.ok()) return s;
  for (const char* b : {"worldsim", "referee", "robot"}) {
    const std::string path = o.bin_dir + "/" + b;
    if (!o.bin_dir.empty() && access(path.c_str(), X_OK) != 0) {
      return Status::Error("--bin-dir: " + path + ": not an executable");
    }
  }
  if (o.jobs < 1 || o.jobs > kMaxJobs) {
    return Status::Error("--jobs: " + std::to_string(o.jobs) + " must be 1.." + std::to_string(kMaxJobs));
  }
  if (o.half_s && (!(*o.half_s > 0.0) || *o.half_s > 86400.0)) {
    return Status::Error("--half: " + std::to_string(*o.half_s) +
                         " must be a positive number of seconds (at most 86400)");
  }
  if (!(o.kick_s > 0.0) || o.kick_s > 120.0) {
    return Status::Error("--kick-s: " + std::to_string(o.kick_s) + " must be in (0, 120] seconds");
  }
  if (o.domain_base != -1 && (o.domain_base < 0 || o.domain_base + o.jobs - 1 > kMaxDomain)) {
    return Status::Error("--domain-base: " + std::to_string(o.domain_base) + " with --jobs " + std::to_string(o.jobs) +
                         " leaves 0.." + std::to_string(kMaxDomain));
  }
  if (o.tournament_path.empty()) o.tournament_path = o.config_dir + "/tournaments/robocup2000.yaml";
  if (!std::filesystem::is_regular_file(o.tournament_path)) {
    return Status::Error("tournament: " + o.tournament_path + ": no such file");
  }
  auto loaded = tour::load_tournament(o.tournament_path);
  if (!loaded) return loaded.status();
  *def = *loaded;
  if (o.seed) def->seed = *o.seed;
  if (o.half_s) def->half_s = *o.half_s;
  for (const std::string& name : def->teams) {
    auto path = team_config_path(o.config_dir, name);
    if (!path) return Status::Error(o.tournament_path + ": teams: " + path.status().message());
    auto team = TeamConfig::load(*path);
    if (!team) return team.status();
    c->teams[name] = *team;
  }
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return field.status();
  c->field = *field;
  auto robot = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!robot) return robot.status();
  c->robot = *robot;
  if (!std::filesystem::exists(o.dds_profile))
    return Status::Error("--dds-profile: " + o.dds_profile + ": no such file");
  if (c->out.empty()) {
    c->out = "results/tournament-" + def->name + "-seed" + std::to_string(def->seed);
  }
  c->state_path = c->out + "/state.json";
  return Status::Ok();
}

// The tournament to go on with: the saved state (--resume), else a new draw.
Expected<tour::Tournament> open_tournament(const Context& c, const tour::TournamentDef& def, bool* resumed) {
  *resumed = false;
  if (c.o.resume && std::filesystem::exists(c.state_path)) {
    std::ifstream in(c.state_path);
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) return Status::Error("resume: " + c.state_path + ": not JSON");
    auto t = tour::tournament_from_json(j);
    if (!t) return Status::Error(c.state_path + ": " + t.status().message());
    const tour::TournamentDef& saved = t->def();
    if (saved.seed != def.seed) {
      return Status::Error("--seed: " + std::to_string(def.seed) + " differs from the resumed tournament's " +
                           std::to_string(saved.seed));
    }
    if (saved.half_s != def.half_s) {
      return Status::Error("--half: " + std::to_string(def.half_s) + " differs from the resumed tournament's " +
                           std::to_string(saved.half_s));
    }
    if (saved.teams != def.teams) {
      return Status::Error("resume: " + c.state_path + " is a tournament of other teams than " + c.o.tournament_path);
    }
    *resumed = true;
    return t;
  }
  return tour::Tournament::create(def);
}

// Writes matches/<id>.json for every forfeit (recorded by the tournament
// from the config, never played).
Status write_forfeits(const Context& c, const tour::Tournament& t) {
  for (const tour::Fixture& f : t.fixtures()) {
    const tour::MatchResult* r = t.result(f.id);
    if (!r || r->forfeit == tour::ForfeitBy::kNone) continue;
    const char* by = r->forfeit == tour::ForfeitBy::kHome   ? "home"
                     : r->forfeit == tour::ForfeitBy::kAway ? "away"
                                                            : "both";
    json j{{"match_id", f.id},
           {"stage", tour::stage_name(f.stage)},
           {"home", f.home},
           {"away", f.away},
           {"score", {r->home_goals, r->away_goals}},
           {"status", "forfeit"},
           {"forfeit_by", by},
           {"seed", f.match_seed}};
    if (Status s = write_file(match_path(c, f.id, ".json"), j.dump(2) + "\n"); !s.ok()) return s;
  }
  return Status::Ok();
}

std::vector<std::string> match_argv(const Context& c, const tour::Fixture& f, double half_s, int domain) {
  char half[32];
  std::snprintf(half, sizeof half, "%.17g", half_s);
  std::vector<std::string> argv{executable_dir() + "/legged",
          "match",
          "--home",
          f.home,
          "--away",
          f.away,
          "--half",
          half,
          "--seed",
          std::to_string(f.match_seed),
          "--result",
          match_path(c, f.id, ".json"),
          "--domain",
          std::to_string(domain),
          "--config-dir",
          c.o.config_dir,
          "--dds-profile",
          c.o.dds_profile,
          "--restart",
          c.o.restart,
          "--max-restarts",
          std::to_string(c.o.max_restarts),
          "--quiet"};
  if (!c.o.bin_dir.empty()) {
    argv.push_back("--bin-dir");
    argv.push_back(c.o.bin_dir);
  }
  if (c.o.security.secure) {
    for (const std::string& a : {std::string("--secure"), std::string("--keys-dir"), c.o.security.keys_dir,
                                 std::string("--identity"), std::string("tournament")}) {
      argv.push_back(a);
    }
  }
  return argv;
}

// Reads a finished match's result; decides a drawn knockout match by a
// shoot-out and adds it (and the match's place in the tournament) to the
// result file.
Expected<tour::MatchResult> read_result(const Context& c, const tour::Tournament& t, const tour::Fixture& f,
                                        int tries) {
  const std::string path = match_path(c, f.id, ".json");
  std::ifstream in(path);
  json r = json::parse(in, nullptr, false);
  in.close();
  if (r.is_discarded() || !r.contains("score")) return Status::Error(f.id + ": no readable result at " + path);
  if (r.value("status", "") != "finished") return Status::Error(f.id + ": match status " + r.value("status", "?"));
  if (r.value("home", "") != f.home || r.value("away", "") != f.away) {
    return Status::Error(f.id + ": " + path + " is a match of other teams");
  }
  tour::MatchResult result;
  result.home_goals = r["score"][0].get<int>();
  result.away_goals = r["score"][1].get<int>();
  r["match_id"] = f.id;
  r["stage"] = tour::stage_name(f.stage);
  r["tries"] = tries;
  if (f.knockout() && result.home_goals == result.away_goals) {
    ShootoutSetup s{c.field,
                    c.robot,
                    c.teams.at(f.home),
                    c.teams.at(f.away),
                    f.match_seed,
                    c.o.kick_s,
                    t.def().max_sudden_death_rounds};
    const auto start = Clock::now();
    auto shootout = simulate_shootout(s);
    if (!shootout) return Status::Error(f.id + ": shoot-out: " + shootout.status().message());
    result.shootout = *shootout;
    r["shootout"] = {{"home_kicks", shootout->home_kicks},
                     {"away_kicks", shootout->away_kicks},
                     {"score", {shootout->home_goals(), shootout->away_goals()}},
                     {"kick_s", c.o.kick_s},
                     {"wall_s", std::chrono::duration<double>(Clock::now() - start).count()}};
    if (shootout->by_lot) r["shootout"]["by_lot"] = *shootout->by_lot == tour::Side::kHome ? "home" : "away";
  }
  if (Status s = write_file(path, r.dump(2) + "\n"); !s.ok()) return s;
  return result;
}

// A match whose launcher failed after the final whistle (a process ended
// with an error) still has its finished result.
bool finished_result(const Context& c, const std::string& id) {
  std::ifstream in(match_path(c, id, ".json"));
  const json r = json::parse(in, nullptr, false);
  return r.is_object() && r.value("status", "") == "finished";
}

// Why a `legged match` child failed: its result's aborted_reason when it
// wrote one, else its exit code.
std::string failed_try_reason(const Context& c, const std::string& id, int exit_code) {
  std::ifstream in(match_path(c, id, ".json"));
  const json r = json::parse(in, nullptr, false);
  if (r.is_object() && r.value("status", "") == "aborted") {
    return "aborted: " + r.value("aborted_reason", std::string("?"));
  }
  return "`legged match` exited with code " + std::to_string(exit_code);
}

// Moves a failed try's result and logs aside as <id>.try<K>.*, so the next
// try starts clean and nothing of the failed one is lost.
void keep_failed_try(const Context& c, const std::string& id, int k) {
  const std::string tag = ".try" + std::to_string(k);
  for (const char* ext : {".json", ".log", ".logs"}) {
    const std::string from = match_path(c, id, ext);
    const std::string to = match_path(c, id, (tag + ext).c_str());
    std::error_code ec;
    if (!std::filesystem::exists(from, ec)) continue;
    std::filesystem::remove_all(to, ec);
    std::filesystem::rename(from, to, ec);
  }
}

void print_summary(const tour::Tournament& t, const std::string& out, double wall_s) {
  const tour::TournamentDef& def = t.def();
  std::printf("%s (seed %llu, %g s halves)\n", def.display_name.c_str(), static_cast<unsigned long long>(def.seed),
              def.half_s);
  if (auto p = t.placings()) {
    std::printf("champion: %s\n", p->champion.c_str());
    for (const char* id : {"final", "third"}) {
      const auto f = t.fixture(id);
      const tour::MatchResult* r = t.result(id);
      if (f && r) {
        std::printf("%s: %s %s %s\n", std::string(id) == "final" ? "final" : "third place", f->home.c_str(),
                    tour::score_text(*r).c_str(), f->away.c_str());
      }
    }
    std::printf("placings: 1 %s, 2 %s, 3 %s, 4 %s\n", p->champion.c_str(), p->runner_up.c_str(), p->third.c_str(),
                p->fourth.c_str());
  }
  std::printf("\n%s\n", tour::pool_tables_markdown(t).c_str());
  std::printf("results: %s  (%.1f s wall this run)\n", out.c_str(), wall_s);
}

struct Running {
  tour::Fixture fixture;
  int slot = 0;
  Clock::time_point start;
};

int play(Context& c, tour::Tournament& t, bool resumed) {
  const auto run_start = Clock::now();
  int forfeits = 0;
  for (const tour::Fixture& f : t.fixtures()) {
    const tour::MatchResult* r = t.result(f.id);
    if (r && r->forfeit != tour::ForfeitBy::kNone) ++forfeits;
  }
  TournamentProgressSample sample;
  sample.total = tour::kMatchCount - forfeits;
  auto count_played = [&] {
    int n = 0;
    for (const tour::Fixture& f : t.fixtures()) {
      const tour::MatchResult* r = t.result(f.id);
      if (r && r->forfeit == tour::ForfeitBy::kNone) ++n;
    }
    return n;
  };
  sample.done = count_played();
  TournamentProgress progress(!c.o.quiet, isatty(STDERR_FILENO) == 1);
  if (resumed) {
    progress.note("resuming " + c.state_path + ": " + std::to_string(sample.done) + "/" + std::to_string(sample.total) +
                  " matches already played");
  }

  ChildProcesses procs;
  std::map<std::string, Running> running;
  std::map<std::string, int> tries;  // plays of each match started this run
  std::set<int> free_slots;
  for (int s = 0; s < c.o.jobs; ++s) free_slots.insert(s);
  std::string failure;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - run_start).count(); };
  auto refresh_sample = [&] {
    sample.elapsed_s = elapsed();
    sample.running.clear();
    for (const auto& [id, r] : running) sample.running.push_back(id);
  };

  while (!t.finished()) {
    if (dds::shutdown_requested()) {
      failure = "interrupted";
      break;
    }
    if (failure.empty()) {
      for (const tour::Fixture& f : t.next_matches()) {
        if (free_slots.empty()) break;
        if (running.count(f.id)) continue;
        const int slot = *free_slots.begin();
        std::error_code ec;
        std::filesystem::remove(match_path(c, f.id, ".json"), ec);
        Status s =
            procs.spawn(f.id, match_argv(c, f, t.def().half_s, c.domain_base + slot), match_path(c, f.id, ".log"));
        if (!s.ok()) {
          failure = f.id + ": " + s.message();
          break;
        }
        free_slots.erase(slot);
        running[f.id] = Running{f, slot, Clock::now()};
        ++tries[f.id];
      }
    }
    if (running.empty()) {
      if (failure.empty()) failure = "no match is playable but the tournament is not finished";
      break;
    }
    for (const ChildProcess& child : procs.poll()) {
      auto it = running.find(child.name);
      if (it == running.end()) continue;
      const Running done = it->second;
      running.erase(it);
      free_slots.insert(done.slot);
      const double wall_s = std::chrono::duration<double>(Clock::now() - done.start).count();
      if (child.exit_code != 0 && !finished_result(c, done.fixture.id)) {
        const std::string id = done.fixture.id;
        const std::string why = failed_try_reason(c, id, child.exit_code);
        // Bad input fails every try alike, and a Ctrl-C stops the tournament.
        if (child.exit_code == cli::kExitBadInput || dds::shutdown_requested() || tries[id] >= c.o.match_tries) {
          failure = id + ": " + why + (tries[id] > 1 ? " (try " + std::to_string(tries[id]) + " of " +
                                                           std::to_string(c.o.match_tries) + ")"
                                                     : "") +
                    " (see " + child.log_path + ")";
          continue;
        }
        keep_failed_try(c, id, tries[id]);
        progress.note(id + ": try " + std::to_string(tries[id]) + " failed: " + why + "; playing it again from seed " +
                      std::to_string(done.fixture.match_seed) + " (kept as " +
                      match_path(c, id, (".try" + std::to_string(tries[id]) + ".json").c_str()) + ")");
        continue;  // not recorded: next_matches() offers it again
      }
      auto result = read_result(c, t, done.fixture, tries[done.fixture.id]);
      if (!result) {
        failure = result.status().message();
        continue;
      }
      if (Status s = t.record(done.fixture.id, *result); !s.ok()) {
        failure = s.message();
        continue;
      }
      if (Status s = save_state(c, t); !s.ok()) {
        failure = s.message();
        continue;
      }
      ++sample.done;
      ++sample.done_this_run;
      refresh_sample();
      char took[32];
      std::snprintf(took, sizeof took, "  (%.1f s)", wall_s);
      progress.match_done(sample, result_line(done.fixture, *result) + took);
    }
    if (!failure.empty() && running.empty()) break;
    refresh_sample();
    progress.tick(sample, sample.elapsed_s);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!running.empty()) {
    // A failure or Ctrl-C: the other matches are stopped, not waited for.
    procs.stop_all();
  }
  progress.finish();
  if (!failure.empty()) {
    return cli::fail(
        "tournament: " + failure + "; the state so far is in " + c.state_path + " (continue with --resume)",
        cli::kExitFailed);
  }
  print_summary(t, c.out, elapsed());
  return cli::kExitOk;
}

}  // namespace

int run_tournament(TournamentOptions o) {
  dds::install_shutdown_handlers();
  Context c;
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  o.security.secure = o.security.secure || dds::secure_from_env();
  if (o.security.secure) {
    if (o.security.keys_dir.empty()) o.security.keys_dir = dds::default_keys_dir(o.config_dir);
    o.security.keys_dir = std::filesystem::absolute(o.security.keys_dir).string();
    // Refused here, once, rather than by every match.
    if (Status s = dds::configure_security(o.security, o.config_dir, dds::SecurityIdentity::tournament()); !s.ok()) {
      return cli::fail(s);
    }
  }
  c.out = o.out_dir;
  c.o = o;
  tour::TournamentDef def;
  if (Status s = validate(&c, &def); !s.ok()) return cli::fail(s);
  if (c.o.domain_base == -1)
    c.domain_base = 1 + static_cast<int>(getpid() % (kMaxDomain - c.o.jobs));
  else
    c.domain_base = c.o.domain_base;

  bool resumed = false;
  auto t = open_tournament(c, def, &resumed);
  if (!t) return cli::fail(t.status());
  std::error_code ec;
  std::filesystem::create_directories(c.out + "/matches", ec);
  if (ec) return cli::fail("--out: cannot create " + c.out + "/matches: " + ec.message());
  if (Status s = write_forfeits(c, *t); !s.ok()) return cli::fail(s, cli::kExitFailed);
  if (Status s = save_state(c, *t); !s.ok()) return cli::fail(s, cli::kExitFailed);
  return play(c, *t, resumed);
}

}  // namespace legged::launch
