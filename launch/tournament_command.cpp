#include "launch/tournament_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "launch/command_configs.h"
#include "robot/core/team_config.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "launch/child_processes.h"
#include "launch/restart_policy.h"
#include "launch/supervisor.h"
#include "launch/tournament/fixture_processes.h"
#include "launch/tournament/tournament_page.h"
#include "launch/tournament/tournament_progress.h"
#include "launch/tournament/tournament_watch.h"
#include "launch/view/static_files.h"
#include "referee/app/tournament/tournament_files.h"
#include "referee/rules/referee_core.h"
#include "referee/tournament/render.h"
#include "referee/tournament/tournament.h"
#include "referee/tournament/tournament_json.h"

namespace legged::launch {

namespace tour = referee::tournament;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

void add_tournament_options(CLI::App& sub, TournamentOptions& o) {
  sub.description(
      "play a whole tournament: the draw, the pools, the knockout, every match over DDS; the tournament\n"
      "referee (`referee --tournament`) runs it and referees every match, this command starts each\n"
      "match's world and robots and shows the progress it reads from the TournamentState topic");
  sub.add_option("tournament", o.tournament_path, "tournament config (default configs/tournaments/robocup2000.yaml)");
  sub.add_option("--jobs", o.jobs, "matches played at once (each is 8 processes)")->capture_default_str();
  sub.add_option_function<double>(
      "--half", [&o](const double& v) { o.half_s = v; }, "half length in simulated seconds (default: the config's)");
  sub.add_option_function<uint64_t>(
      "--seed", [&o](const uint64_t& v) { o.seed = v; },
      "tournament seed: the draw and every match seed (default: the config's)");
  sub.add_option("--out", o.out_dir, "output directory (default results/tournament-<name>-seed<N>/)");
  sub.add_flag("--resume", o.resume, "continue from --out's state.json; finished matches are not replayed");
  sub.add_option("--domain-base", o.domain_base,
                  "first DDS domain id; match slots use domain-base .. domain-base+jobs-1 (default: from the pid)");
  sub.add_option("--tournament-domain", o.tournament_domain,
                  "DDS domain of the referee's TournamentState (default: domain-base + jobs)");
  sub.add_option("--camera", o.camera, "every match's camera mode, as `legged match --camera`")
      ->check(CLI::IsMember({"image", "blobs"}))
      ->capture_default_str();
  sub.add_option("--match-logs", o.match_logs,
                  "the referee writes each match's log as matches/<id>.jsonl or .mcap (`legged match --log`)")
      ->check(CLI::IsMember({"jsonl", "mcap"}));
  add_config_dir_option(sub, &o.config_dir);
  sub.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  sub.add_option("--kick-s", o.kick_s, "simulated seconds of one penalty kick")->capture_default_str();
  sub.add_flag("--quiet", o.quiet, "no progress on stderr");
  sub.add_option("--match-tries", o.match_tries,
                  "plays of a match that ends aborted (from its seed) before the tournament gives up")
      ->capture_default_str();
  sub.add_option("--restart", o.restart,
                  "each match's world and robots, as `legged match --restart`: on-failure or never")
      ->capture_default_str();
  sub.add_option("--max-restarts", o.max_restarts, "each match's world and robots, as `legged match --max-restarts`")
      ->capture_default_str();
  dds::add_secure_options(sub, o.security);
  sub.add_option("--bin-dir", o.bin_dir, "run referee, worldsim and robot from here (default: beside legged)");
  sub.add_flag("--view", o.view,
                "serve the tournament's page in the browser (pool tables, knockout tree, live scores, a replay\n"
                "of every finished match; docs/tournament.md) and keep serving it after the end until Ctrl-C");
  view::add_view_serve_options(sub, o.view_serve);
}

namespace {

constexpr int kMaxJobs = 16;
constexpr int kMaxDomain = dds::kMaxDomainId;
constexpr int kMaxMatchTries = 10;
// How long a finished match's world and robots get to end by themselves.
constexpr milliseconds kEndGrace{15000};

struct Context {
  TournamentOptions o;
  referee::TournamentFiles files;
  std::map<std::string, TeamConfig> teams;
  int domain_base = 0;
  int tournament_domain = 0;
};

Status validate(Context* c, tour::TournamentDef* def) {
  TournamentOptions& o = c->o;
  if (o.match_tries < 1 || o.match_tries > kMaxMatchTries) {
    return Status::Error("--match-tries: " + std::to_string(o.match_tries) + " must be 1.." +
                         std::to_string(kMaxMatchTries));
  }
  if (auto mode = parse_restart_mode(o.restart); !mode) return mode.status();
  if (Status s = check_restart_policy({RestartMode::kOnFailure, o.max_restarts, 100}); !s.ok()) return s;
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
  if (o.tournament_domain != -1) {
    if (Status s = dds::check_domain_id(o.tournament_domain); !s.ok()) {
      return Status::Error("--tournament-domain: " + std::to_string(o.tournament_domain) + " is out of range 0.." +
                           std::to_string(kMaxDomain));
    }
  } else if (o.domain_base != -1 && o.domain_base + o.jobs > kMaxDomain) {
    return Status::Error("--domain-base: " + std::to_string(o.domain_base) + " with --jobs " + std::to_string(o.jobs) +
                         " leaves no domain for the tournament's state (give --tournament-domain)");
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
  // Every config the processes will read is checked here, so a bad file is
  // reported once, as bad input, before anything starts.
  std::vector<TeamRequest> requests;
  for (const std::string& name : def->teams) requests.push_back({"teams", name});
  auto configs = load_command_configs(o.tournament_path, o.config_dir, requests);
  if (!configs) return configs.status();
  for (const TeamConfig& team : configs->teams) c->teams[team.name] = team;
  if (!std::filesystem::exists(o.dds_profile))
    return Status::Error("--dds-profile: " + o.dds_profile + ": no such file");
  if (o.bin_dir.empty()) o.bin_dir = executable_dir();
  for (const char* b : {"worldsim", "referee", "robot"}) {
    const std::string path = o.bin_dir + "/" + b;
    if (access(path.c_str(), X_OK) != 0) return Status::Error("--bin-dir: " + path + ": not an executable");
  }
  if (c->files.out.empty()) c->files.out = "results/tournament-" + def->name + "-seed" + std::to_string(def->seed);
  return Status::Ok();
}

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// `referee --tournament`: the same tournament, output, domains and configs.
std::vector<std::string> referee_argv(const Context& c, const tour::TournamentDef& def) {
  const TournamentOptions& o = c.o;
  std::vector<std::string> argv{o.bin_dir + "/referee",
                                "--tournament", o.tournament_path,
                                "--jobs", std::to_string(o.jobs),
                                "--half", number_text(def.half_s),
                                "--seed", std::to_string(def.seed),
                                "--out", c.files.out,
                                "--domain", std::to_string(c.tournament_domain),
                                "--domain-base", std::to_string(c.domain_base),
                                "--config-dir", o.config_dir,
                                "--dds-profile", o.dds_profile,
                                "--camera", o.camera,
                                "--kick-s", number_text(o.kick_s),
                                "--match-tries", std::to_string(o.match_tries)};
  if (o.resume) argv.push_back("--resume");
  if (!o.match_logs.empty()) {
    argv.push_back("--match-logs");
    argv.push_back(o.match_logs);
  }
  if (o.security.secure) {
    for (const std::string& a : {std::string("--secure"), std::string("--keys-dir"), o.security.keys_dir}) {
      argv.push_back(a);
    }
  }
  return argv;
}

// The tournament as the referee last saved it (its state.json).
std::optional<tour::Tournament> read_saved(const Context& c) {
  std::ifstream in(c.files.state_path());
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  auto t = tour::tournament_from_json(j);
  if (!t) return std::nullopt;
  return *t;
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

// The tournament's run from the launcher's side: the referee process, the
// world and robots of every match it schedules, the progress.
class TournamentLauncher {
 public:
  TournamentLauncher(Context& c, const tour::TournamentDef& def, const tour::Tournament& start)
      : c_(c), def_(def), progress_(!c.o.quiet, isatty(STDERR_FILENO) == 1) {
    for (const tour::Fixture& f : start.fixtures()) {
      const tour::MatchResult* r = start.result(f.id);
      if (r && r->forfeit == tour::ForfeitBy::kNone) already_played_.insert(f.id);
    }
    sample_.total = referee::playable_count(start);
    sample_.done = referee::played_count(start);
  }

  int run(bool resumed) {
    start_ = Clock::now();
    if (resumed) {
      progress_.note("resuming " + c_.files.state_path() + ": " + std::to_string(sample_.done) + "/" +
                     std::to_string(sample_.total) + " matches already played");
    }
    if (c_.o.view) {
      TournamentPageDef def{c_.o.view_serve,    view::default_web_dir(executable_dir()),
                            executable_dir() + "/legged", c_.o.config_dir, c_.o.dds_profile,
                            c_.files.out};
      auto page = TournamentPage::start(def);
      if (!page) return cli::fail(page.status());
      page_ = std::move(*page);
      progress_.note("watch it at " + page_->url());
    }
    const std::string referee_log = c_.files.out + "/referee.log";
    // Appended to on --resume: the earlier runs' referee output is kept.
    if (Status s = referee_.spawn("referee", referee_argv(c_, def_), referee_log, c_.o.resume); !s.ok()) {
      return cli::fail("tournament: " + s.message(), cli::kExitFailed);
    }
    auto watch = TournamentWatch::create(c_.tournament_domain, c_.o.dds_profile);
    if (!watch) {
      referee_.stop_all();
      return cli::fail("tournament: cannot watch the TournamentState: " + watch.status().message(), cli::kExitFailed);
    }
    watch_ = std::move(*watch);

    std::optional<int> referee_exit;
    bool interrupted = false;
    while (!referee_exit) {
      if (dds::shutdown_requested()) {
        interrupted = true;
        break;
      }
      for (const ChildProcess& p : referee_.poll()) referee_exit = p.exit_code;
      if (watch_->poll()) {
        react(*watch_->latest());
        if (page_) page_->update(*watch_->latest());
      }
      step_fixtures();
      refresh_sample();
      progress_.tick(sample_, sample_.elapsed_s);
      std::this_thread::sleep_for(milliseconds(20));
    }
    // On SIGTERM the referee stops its matches and saves the state; it is
    // gone before any world or robot is stopped, so nothing more is decided.
    if (interrupted) referee_.stop_all();
    if (!interrupted && watch_->poll()) react(*watch_->latest());
    // A match still running after a finished tournament ends by itself;
    // after a failure or an interrupt it is stopped at once.
    const bool referee_finished = !interrupted && referee_exit && *referee_exit == 0;
    for (auto& [id, f] : fixtures_) f->end(referee_finished ? kEndGrace : milliseconds(0), false);
    for (auto& f : fixtures_) ending_.push_back(std::move(f.second));
    fixtures_.clear();
    if (!referee_finished) {
      for (auto& f : ending_) f->stop_now();
    }
    while (std::any_of(ending_.begin(), ending_.end(), [](const auto& f) { return !f->ended(); })) {
      step_fixtures();
      std::this_thread::sleep_for(milliseconds(20));
    }
    auto saved = read_saved(c_);
    if (saved) announce_all(*saved);
    progress_.finish();
    const std::string then = "; the state so far is in " + c_.files.state_path() + " (continue with --resume)";
    if (interrupted) return cli::fail("tournament: interrupted" + then, cli::kExitFailed);
    if (*referee_exit != 0 || !saved || !saved->finished()) {
      std::string why = "the tournament referee exited with code " + std::to_string(*referee_exit);
      const std::string tail = tail_of(referee_log, 6);
      if (!tail.empty()) why += "; the end of " + referee_log + ":\n" + tail;
      return cli::fail("tournament: " + why + then,
                       *referee_exit == cli::kExitBadInput ? cli::kExitBadInput : cli::kExitFailed);
    }
    print_summary(*saved, c_.files.out, elapsed());
    if (page_) serve_until_interrupted();
    return cli::kExitOk;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // --view after the end: the page (and its replays) until Ctrl-C.
  void serve_until_interrupted() {
    if (watch_->poll()) page_->update(*watch_->latest());
    std::fflush(stdout);
    progress_.note("finished; the page stays at " + page_->url() + " until Ctrl-C");
    while (!dds::shutdown_requested()) std::this_thread::sleep_for(milliseconds(100));
  }

  bool domain_busy(int domain) const {
    for (const auto& [id, f] : fixtures_) {
      if (f->domain() == domain && !f->ended()) return true;
    }
    for (const auto& f : ending_) {
      if (f->domain() == domain && !f->ended()) return true;
    }
    return false;
  }

  void retire(const std::string& id, milliseconds grace, bool finished) {
    auto it = fixtures_.find(id);
    if (it == fixtures_.end()) return;
    it->second->end(grace, finished);
    ending_.push_back(std::move(it->second));
    fixtures_.erase(it);
  }

  // Follows the referee's schedule (the protocol in idl/tournament.idl).
  void react(const msg::TournamentState& state) {
    live_.clear();
    for (const msg::TournamentMatch& m : state.matches()) {
      const std::string id = m.id().to_string();
      if (id.empty()) continue;
      const bool in_play = m.status() == msg::MATCH_STATUS_SCHEDULED || m.status() == msg::MATCH_STATUS_PLAYING;
      auto it = fixtures_.find(id);
      if (it != fixtures_.end() && (!in_play || it->second->launch().attempt != m.attempt())) {
        // Finished: its processes end by themselves; given up or played
        // again: the old attempt's are stopped.
        const bool finished = m.status() == msg::MATCH_STATUS_FINISHED;
        retire(id, finished ? kEndGrace : milliseconds(0), finished);
      }
      if (m.status() == msg::MATCH_STATUS_FINISHED) announce(id);
      if (!in_play) continue;
      live_.push_back(live_text(m));
      if (fixtures_.count(id) || started_.count({id, m.attempt()})) continue;
      if (domain_busy(m.domain())) continue;  // the last match on it is still ending; next poll
      start_fixture(state, m);
    }
  }

  static std::string live_text(const msg::TournamentMatch& m) {
    if (m.status() != msg::MATCH_STATUS_PLAYING) return m.id().to_string();
    char text[96];
    std::snprintf(text, sizeof text, "%s %u-%u h%u %s", m.id().c_str(), m.home_goals(), m.away_goals(), m.half(),
                  format_duration(m.half_remaining_s()).c_str());
    return text;
  }

  void start_fixture(const msg::TournamentState& state, const msg::TournamentMatch& m) {
    const std::string id = m.id().to_string();
    started_.insert({id, m.attempt()});
    started_at_[id] = Clock::now();
    FixtureLaunch l;
    l.id = id;
    l.attempt = m.attempt();
    MatchOptions& mo = l.match;
    mo.home = m.home_team().to_string();
    mo.away = m.away_team().to_string();
    mo.half_s = state.half_s();
    mo.seed = m.seed();
    mo.camera = c_.o.camera;
    mo.domain_id = m.domain();
    mo.config_dir = c_.o.config_dir;
    mo.dds_profile = c_.o.dds_profile;
    mo.restart = c_.o.restart;
    mo.max_restarts = c_.o.max_restarts;
    mo.bin_dir = c_.o.bin_dir;
    mo.security = c_.o.security;
    auto display = [&](const std::string& team) {
      auto t = c_.teams.find(team);
      return t == c_.teams.end() ? team : t->second.display_name;
    };
    l.home_display = display(mo.home);
    l.away_display = display(mo.away);
    l.logs_dir = c_.files.match_path(id, ".logs");
    std::error_code ec;
    std::filesystem::create_directories(l.logs_dir, ec);
    auto f = std::make_unique<FixtureProcesses>(std::move(l));
    if (Status s = f->start(); !s.ok()) {
      progress_.note(id + ": cannot start its processes: " + s.message());
      f->end(milliseconds(0), false);
      ending_.push_back(std::move(f));
      return;
    }
    fixtures_[id] = std::move(f);
  }

  void step_fixtures() {
    for (auto& [id, f] : fixtures_) {
      f->step();
      if (f->aborted() && !aborted_noted_.count({id, f->launch().attempt})) {
        aborted_noted_.insert({id, f->launch().attempt});
        progress_.note(id + ": try " + std::to_string(f->launch().attempt) + " aborted: " + f->aborted_reason() +
                       "; its referee will play it again or give up");
      }
    }
    for (auto& f : ending_) f->step();
    ending_.erase(std::remove_if(ending_.begin(), ending_.end(), [](const auto& f) { return f->ended(); }),
                  ending_.end());
  }

  // One progress line per match finished in this run, with its result as
  // the referee saved it.
  void announce(const std::string& id) {
    if (already_played_.count(id) || announced_.count(id)) return;
    auto saved = read_saved(c_);
    if (!saved) return;  // the next state's announce or the end's reads it again
    const tour::MatchResult* r = saved->result(id);
    auto f = saved->fixture(id);
    if (!r || !f) return;
    announced_.insert(id);
    ++sample_.done;
    ++sample_.done_this_run;
    refresh_sample();
    std::string line = id + "  " + f->home + " " + tour::score_text(*r) + " " + f->away;
    if (auto at = started_at_.find(id); at != started_at_.end()) {
      char took[32];
      std::snprintf(took, sizeof took, "  (%.1f s)", std::chrono::duration<double>(Clock::now() - at->second).count());
      line += took;
    }
    progress_.match_done(sample_, line);
  }

  void announce_all(const tour::Tournament& t) {
    for (const tour::Fixture& f : t.fixtures()) {
      const tour::MatchResult* r = t.result(f.id);
      if (r && r->forfeit == tour::ForfeitBy::kNone) announce(f.id);
    }
  }

  void refresh_sample() {
    sample_.elapsed_s = elapsed();
    sample_.running = live_;
  }

  Context& c_;
  const tour::TournamentDef& def_;
  TournamentProgress progress_;
  TournamentProgressSample sample_;
  ChildProcesses referee_;
  std::unique_ptr<TournamentWatch> watch_;
  std::unique_ptr<TournamentPage> page_;
  std::map<std::string, std::unique_ptr<FixtureProcesses>> fixtures_;  // the attempt in play, by match id
  std::vector<std::unique_ptr<FixtureProcesses>> ending_;
  std::set<std::pair<std::string, int>> started_;        // (match id, attempt)
  std::set<std::pair<std::string, int>> aborted_noted_;
  std::map<std::string, Clock::time_point> started_at_;
  std::set<std::string> already_played_;  // before this run
  std::set<std::string> announced_;
  std::vector<std::string> live_;
  Clock::time_point start_;
};

}  // namespace

int run_tournament(TournamentOptions o) {
  dds::install_shutdown_handlers();
  Context c;
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  // Refused here, once, rather than by every process.
  if (Status s = dds::configure_launcher_security(&o.security, o.config_dir, dds::SecurityIdentity::tournament());
      !s.ok()) {
    return cli::fail(s);
  }
  if (o.view && o.match_logs.empty()) o.match_logs = "mcap";  // every finished match gets a replay
  c.files.out = o.out_dir;
  c.o = o;
  tour::TournamentDef def;
  if (Status s = validate(&c, &def); !s.ok()) return cli::fail(s);
  if (c.o.domain_base == -1) {
    c.domain_base = 1 + static_cast<int>(getpid() % (kMaxDomain - c.o.jobs));
  } else {
    c.domain_base = c.o.domain_base;
  }
  c.tournament_domain = c.o.tournament_domain != -1 ? c.o.tournament_domain : c.domain_base + c.o.jobs;
  if (c.tournament_domain >= c.domain_base && c.tournament_domain < c.domain_base + c.o.jobs) {
    return cli::fail("--tournament-domain: " + std::to_string(c.tournament_domain) + " is one of the match domains " +
                     std::to_string(c.domain_base) + ".." + std::to_string(c.domain_base + c.o.jobs - 1));
  }
  // The resumed state is checked here too, so a mismatch is bad input
  // before anything starts; the referee reads it again itself.
  bool resumed = false;
  auto t = referee::open_tournament(c.files, def, c.o.tournament_path, c.o.resume, &resumed);
  if (!t) return cli::fail(t.status());
  std::error_code ec;
  std::filesystem::create_directories(c.files.matches_dir(), ec);
  if (ec) return cli::fail("--out: cannot create " + c.files.matches_dir() + ": " + ec.message());
  TournamentLauncher launcher(c, def, *t);
  return launcher.run(resumed);
}

}  // namespace legged::launch
