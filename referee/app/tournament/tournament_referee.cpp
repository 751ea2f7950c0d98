#include "referee/app/tournament/tournament_referee.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "common/cli/cli_support.h"
#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/dds/dds_context.h"
#include "common/dds/shutdown.h"
#include "common/dds/topics.h"
#include "common/field/field_model.h"
#include "referee/app/tournament/fixture_referee.h"
#include "referee/app/tournament/tournament_files.h"
#include "referee/app/tournament/tournament_state_msg.h"
#include "referee/tournament/render.h"
#include "referee/tournament/tournament_def.h"
#include "robot/perception/robots/robot_distance_file.h"
#include "tournamentPubSubTypes.h"

namespace legged::referee {

namespace tour = tournament;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

namespace {

struct Setup {
  TournamentRefereeOptions o;
  tour::TournamentDef def;
  TournamentFiles files;
  FieldModel field;
  RobotModel robot;
  robot::RobotDistanceFit robot_distance;
  std::map<std::string, TeamConfig> teams;
};

Status validate(Setup* s) {
  TournamentRefereeOptions& o = s->o;
  if (o.jobs < 1 || o.jobs > kMaxTournamentJobs) {
    return Status::Error("--jobs: " + std::to_string(o.jobs) + " must be 1.." + std::to_string(kMaxTournamentJobs));
  }
  if (o.match_tries < 1 || o.match_tries > kMaxMatchTries) {
    return Status::Error("--match-tries: " + std::to_string(o.match_tries) + " must be 1.." +
                         std::to_string(kMaxMatchTries));
  }
  if (o.half_s && (!(*o.half_s > 0.0) || *o.half_s > 86400.0)) {
    return Status::Error("--half: " + std::to_string(*o.half_s) +
                         " must be a positive number of seconds (at most 86400)");
  }
  if (!(o.kick_s > 0.0) || o.kick_s > 120.0) {
    return Status::Error("--kick-s: " + std::to_string(o.kick_s) + " must be in (0, 120] seconds");
  }
  if (!o.log_ext.empty() && o.log_ext != ".jsonl" && o.log_ext != ".mcap") {
    return Status::Error("--match-logs: " + o.log_ext + " must be jsonl or mcap");
  }
  if (o.domain_base == -1) o.domain_base = o.domain_id + 1;
  if (o.domain_base < 0 || o.domain_base + o.jobs - 1 > dds::kMaxDomainId) {
    return Status::Error("--domain-base: " + std::to_string(o.domain_base) + " with --jobs " + std::to_string(o.jobs) +
                         " leaves 0.." + std::to_string(dds::kMaxDomainId));
  }
  if (o.domain_id >= o.domain_base && o.domain_id < o.domain_base + o.jobs) {
    return Status::Error("--domain: " + std::to_string(o.domain_id) + " is one of the match domains " +
                         std::to_string(o.domain_base) + ".." + std::to_string(o.domain_base + o.jobs - 1));
  }
  if (!std::filesystem::is_regular_file(o.tournament_path)) {
    return Status::Error("--tournament: " + o.tournament_path + ": no such file");
  }
  auto def = tour::load_tournament(o.tournament_path);
  if (!def) return def.status();
  s->def = *def;
  if (o.tournament_seed) s->def.seed = *o.tournament_seed;
  if (o.half_s) s->def.half_s = *o.half_s;
  for (const std::string& name : s->def.teams) {
    auto path = team_config_path(o.config_dir, name);
    if (!path) return Status::Error(o.tournament_path + ": teams: " + path.status().message());
    auto team = TeamConfig::load(*path);
    if (!team) return team.status();
    s->teams[name] = *team;
  }
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return field.status();
  s->field = *field;
  auto robot = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!robot) return robot.status();
  s->robot = *robot;
  auto robot_distance = robot::load_robot_distance(robot::robot_distance_path(o.config_dir));
  if (!robot_distance) return robot_distance.status();
  s->robot_distance = *robot_distance;
  if (o.rules_path.empty()) o.rules_path = o.config_dir + "/rules/robocup2000.yaml";
  if (!std::filesystem::is_regular_file(o.rules_path)) return Status::Error("--rules: " + o.rules_path + ": no such file");
  s->files.out = o.out_dir.empty() ? "results/tournament-" + s->def.name + "-seed" + std::to_string(s->def.seed)
                                   : o.out_dir;
  return Status::Ok();
}

// The tournament's run: its state machine, the match referees in play, and
// the TournamentState writer.
class TournamentRun {
 public:
  TournamentRun(Setup& s, tour::Tournament& t, dds::TopicWriter<msg::TournamentState, msg::TournamentStatePubSubType>& w)
      : s_(s), t_(t), writer_(w) {
    for (int k = 0; k < s_.o.jobs; ++k) free_slots_.insert(k);
    for (const tour::Fixture& f : t_.fixtures()) {
      if (t_.result(f.id)) result_paths_[f.id] = s_.files.match_path(f.id, ".json");
    }
  }

  int run() {
    const auto start = Clock::now();
    publish();
    while (!t_.finished()) {
      if (dds::shutdown_requested() && failure_.empty()) failure_ = "interrupted";
      reap();
      if (failure_.empty()) schedule();
      if (running_.empty() && !t_.finished()) {
        if (failure_.empty()) failure_ = "no match is playable but the tournament is not finished";
        break;
      }
      if (!failure_.empty()) dds::request_shutdown();  // the other matches' referees stop too
      publish_if_due();
      std::this_thread::sleep_for(milliseconds(50));
    }
    running_.clear();  // joins what still runs
    publish();
    std::this_thread::sleep_for(milliseconds(1000));  // the last state reaches every reader
    if (!failure_.empty()) {
      return cli::fail("tournament: " + failure_ + "; the state so far is in " + s_.files.state_path() +
                           " (continue with --resume)",
                       cli::kExitFailed);
    }
    std::fprintf(stderr, "tournament: finished in %.1f s wall; results in %s\n",
                 std::chrono::duration<double>(Clock::now() - start).count(), s_.files.out.c_str());
    return cli::kExitOk;
  }

 private:
  void schedule() {
    for (const tour::Fixture& f : t_.next_matches()) {
      if (free_slots_.empty()) return;
      if (running_.count(f.id)) continue;
      const int slot = *free_slots_.begin();
      free_slots_.erase(slot);
      const int attempt = ++attempts_[f.id];
      std::error_code ec;
      std::filesystem::remove(s_.files.match_path(f.id, ".json"), ec);
      std::filesystem::create_directories(s_.files.match_path(f.id, ".logs"), ec);
      std::filesystem::remove(s_.files.referee_result_path(f.id), ec);
      RefereeNodeOptions m;
      static_cast<dds::ProcessOptions&>(m) = s_.o;
      m.domain_id = s_.o.domain_base + slot;
      m.seed = f.match_seed;
      m.home = f.home;
      m.away = f.away;
      m.half_s = s_.def.half_s;
      m.rules_path = s_.o.rules_path;
      m.result_path = s_.files.referee_result_path(f.id);
      if (!s_.o.log_ext.empty()) m.log_path = s_.files.match_path(f.id, s_.o.log_ext);
      m.camera_mode = s_.o.camera_mode;
      FixtureResultSetup r{s_.field, s_.robot, s_.robot_distance, s_.teams.at(f.home), s_.teams.at(f.away), s_.o.kick_s,
                           s_.def.max_sudden_death_rounds};
      auto ref = std::make_unique<FixtureReferee>(std::move(m), f, std::move(r), s_.files, attempt);
      ref->start();
      slots_[f.id] = slot;
      running_[f.id] = std::move(ref);
      std::fprintf(stderr, "tournament: %s (%s v %s, seed %llu) on domain %d, try %d\n", f.id.c_str(), f.home.c_str(),
                   f.away.c_str(), static_cast<unsigned long long>(f.match_seed), s_.o.domain_base + slot, attempt);
      dirty_ = true;
    }
  }

  void reap() {
    for (auto it = running_.begin(); it != running_.end();) {
      FixtureReferee& ref = *it->second;
      if (!ref.done()) {
        ++it;
        continue;
      }
      ref.join();
      const tour::Fixture f = ref.fixture();
      const int attempt = ref.attempt();
      MatchLive last = ref.live();
      free_slots_.insert(slots_[f.id]);
      auto outcome = ref.outcome();
      it = running_.erase(it);
      dirty_ = true;
      if (!outcome) {
        if (!failure_.empty() || dds::shutdown_requested()) {
          if (failure_.empty()) failure_ = "interrupted";
          continue;
        }
        if (attempt >= s_.o.match_tries) {
          failure_ = outcome.status().message() + " (try " + std::to_string(attempt) + " of " +
                     std::to_string(s_.o.match_tries) + "; see " + s_.files.match_path(f.id, ".logs") + ")";
          continue;
        }
        keep_failed_try(s_.files, f.id, attempt);
        std::fprintf(stderr, "tournament: %s: try %d failed: %s; playing it again from seed %llu\n", f.id.c_str(),
                     attempt, outcome.status().message().c_str(), static_cast<unsigned long long>(f.match_seed));
        last.status = MatchStatus::kWaiting;
        live_[f.id] = last;
        continue;  // not recorded: next_matches() offers it again
      }
      if (Status st = t_.record(f.id, *outcome); !st.ok()) {
        failure_ = st.message();
        continue;
      }
      if (Status st = save_tournament(s_.files, t_); !st.ok()) {
        failure_ = st.message();
        continue;
      }
      last.status = MatchStatus::kFinished;
      live_[f.id] = last;
      result_paths_[f.id] = s_.files.match_path(f.id, ".json");
      std::fprintf(stderr, "tournament: %s  %s %s %s\n", f.id.c_str(), f.home.c_str(),
                   tour::score_text(*outcome).c_str(), f.away.c_str());
    }
  }

  void publish_if_due() {
    const auto now = Clock::now();
    bool moved = false;
    for (const auto& [id, ref] : running_) {
      const MatchLive l = ref->live();
      auto seen = live_.find(id);
      if (seen == live_.end() || seen->second.tick != l.tick || seen->second.status != l.status) moved = true;
    }
    // Nothing is republished while nothing changes: a late reader gets the
    // newest revision from the writer's history (transient local).
    if (dirty_ || (moved && now - last_publish_ >= milliseconds(200))) {
      publish();
    }
  }

  void publish() {
    for (const auto& [id, ref] : running_) live_[id] = ref->live();
    TournamentStateInfo info{s_.files.out, s_.o.jobs, !failure_.empty(), failure_};
    msg::TournamentState m = to_state_msg(t_, live_, info, result_paths_);
    m.revision(++revision_);
    if (!writer_.write(m)) std::fprintf(stderr, "tournament: TournamentState revision %u refused by DDS\n", revision_);
    last_publish_ = Clock::now();
    dirty_ = false;
  }

  Setup& s_;
  tour::Tournament& t_;
  dds::TopicWriter<msg::TournamentState, msg::TournamentStatePubSubType>& writer_;
  std::map<std::string, std::unique_ptr<FixtureReferee>> running_;
  std::map<std::string, int> slots_;
  std::map<std::string, int> attempts_;
  std::map<std::string, MatchLive> live_;
  std::map<std::string, std::string> result_paths_;
  std::set<int> free_slots_;
  std::string failure_;
  uint32_t revision_ = 0;
  bool dirty_ = true;
  Clock::time_point last_publish_;
};

}  // namespace

int run_tournament_referee(TournamentRefereeOptions o) {
  dds::install_shutdown_handlers();
  Setup s;
  s.o = std::move(o);
  if (Status st = validate(&s); !st.ok()) return cli::fail(st);
  bool resumed = false;
  auto t = open_tournament(s.files, s.def, s.o.tournament_path, s.o.resume, &resumed);
  if (!t) return cli::fail(t.status());
  std::error_code ec;
  std::filesystem::create_directories(s.files.matches_dir(), ec);
  if (ec) return cli::fail("--out: cannot create " + s.files.matches_dir() + ": " + ec.message());
  if (Status st = lock_output(s.files); !st.ok()) return cli::fail(st, cli::kExitFailed);
  if (Status st = write_forfeits(s.files, *t); !st.ok()) return cli::fail(st, cli::kExitFailed);
  if (Status st = save_tournament(s.files, *t); !st.ok()) return cli::fail(st, cli::kExitFailed);
  if (resumed) {
    std::fprintf(stderr, "tournament: resuming %s: %d/%d matches already played\n", s.files.state_path().c_str(),
                 played_count(*t), playable_count(*t));
  }

  auto ctx = dds::DdsContext::create(s.o.domain_id, s.o.dds_profile, "legged tournament referee");
  if (!ctx) return cli::fail(ctx.status(), cli::kExitFailed);
  dds::TopicWriter<msg::TournamentState, msg::TournamentStatePubSubType> writer;
  if (Status st = writer.init(**ctx, dds::kTournamentState.name, dds::kTournamentState.writer_profile); !st.ok()) {
    return cli::fail(st, cli::kExitFailed);
  }
  TournamentRun run(s, *t, writer);
  return run.run();
}

}  // namespace legged::referee
