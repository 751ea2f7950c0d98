// The world journal benchmark (docs/performance.md,
// "Journal and replay"). Two measurements, in one run:
//
//  1. Journaling cost: plays `--pairs` pairs of full matches over DDS with
//     the real processes started by hand (worldsim, referee, six robots; not
//     `legged match`, which always journals), one match of each pair without
//     `worldsim --journal` and one with it, alternating, and reports the
//     world's ticks per second of each (from worldsim --timing-out: one tick
//     = its own work + its wait for the robots + its wait for the referee,
//     start-up excluded) and the time its journal writes took.
//     Target: journaling costs at most 5 % of the ticks per second.
//  2. Replay: reads the journal the last journaled match wrote (or --journal
//     FILE, skipping step 1) and replays it into a fresh World
//     (worldsim/journal/world_journal.h, exactly what `worldsim --resume`
//     does before it goes on), timing the read and the replay.
//     Target: a full 2 x 10 min match replays in under 5 s.
//
//   build/bin/journal_replay [--half 600] [--seed 1] [--camera blobs|image] [--pairs 1]
//                            [--domain 165] [--dir DIR] [--json]
//   build/bin/journal_replay --journal FILE [--json]
//
// Prints a summary, and with --json one JSON object. Exit 2 on bad input,
// 1 when a match or the replay fails.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "common/journal/journal.h"
#include "worldsim/journal/world_journal.h"

namespace {

using Clock = std::chrono::steady_clock;
using legged::worldsim::MatchHeader;

int fail(const std::string& what, int code) {
  std::fprintf(stderr, "error: journal_replay: %s\n", what.c_str());
  return code;
}

pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);
    std::FILE* out = std::freopen(log.c_str(), "w", stderr);
    (void)out;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return pid;
}

struct MatchRun {
  bool ok = false;
  double ticks = 0;
  double us_per_tick = 0;  // world + robot wait + referee wait
  double journal_us_per_tick = 0;
  double world_us_per_tick = 0;
  std::string truth_hash;
};

// One full match with the processes started by hand; worldsim journals to
// `journal` unless it is empty.
MatchRun play(const std::string& bin, const std::string& dir, const std::string& half, const std::string& seed,
              const std::string& camera, int domain, const std::string& journal) {
  const std::vector<std::string> common = {"--domain", std::to_string(domain), "--seed", seed};
  auto with = [&](std::vector<std::string> v) {
    v.insert(v.end(), common.begin(), common.end());
    return v;
  };
  const std::string result = dir + "/result.json", timing = dir + "/worldsim.timing.json";
  std::filesystem::remove(result);
  std::filesystem::remove(timing);
  std::vector<pid_t> others;
  const pid_t referee = spawn(with({bin + "/referee", "--home", "unsw", "--away", "cmu", "--half", half, "--result",
                                    result, "--camera", camera}),
                              dir + "/referee.log");
  for (const char* team : {"red", "blue"}) {
    for (int player = 1; player <= 3; ++player) {
      others.push_back(spawn(with({bin + "/robot", "--team", team, "--player", std::to_string(player),
                                   "--team-config", std::string(team) == "red" ? "unsw" : "cmu"}),
                             dir + "/robot-" + team + "-" + std::to_string(player) + ".log"));
    }
  }
  std::vector<std::string> world = with({bin + "/worldsim", "--camera", camera, "--timing-out", timing});
  if (!journal.empty()) {
    world.push_back("--journal");
    world.push_back(journal);
  }
  const pid_t worldsim = spawn(world, dir + "/worldsim.log");
  int status = 0;
  waitpid(worldsim, &status, 0);
  const bool world_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  int ref_status = 0;
  waitpid(referee, &ref_status, 0);
  for (pid_t p : others) {
    int s = 0;
    waitpid(p, &s, 0);
  }
  MatchRun run;
  std::ifstream t(timing), r(result);
  const nlohmann::json tj = nlohmann::json::parse(t, nullptr, false);
  const nlohmann::json rj = nlohmann::json::parse(r, nullptr, false);
  if (!world_ok || tj.is_discarded() || rj.is_discarded()) return run;
  run.ok = true;
  run.ticks = tj.value("ticks", 0.0);
  run.world_us_per_tick = tj.value("world_us_per_tick", 0.0);
  run.us_per_tick = run.world_us_per_tick + tj.value("robot_wait_us_per_tick", 0.0) +
                    tj.value("referee_wait_us_per_tick", 0.0);
  run.journal_us_per_tick = tj.value("journal_us_per_tick", 0.0);
  run.truth_hash = rj.value("truth_hash", "");
  return run;
}

struct ReplayRun {
  bool ok = false;
  std::string error;
  double read_ms = 0, replay_ms = 0;
  int64_t ticks = 0;
  uint64_t bytes = 0;
  uint64_t final_hash = 0;
};

ReplayRun replay(const std::string& path) {
  ReplayRun out;
  const auto t0 = Clock::now();
  auto contents = legged::journal::read(path);
  const auto t1 = Clock::now();
  if (!contents) {
    out.error = contents.status().message();
    return out;
  }
  if (contents->records.empty()) {
    out.error = path + ": empty";
    return out;
  }
  auto header = legged::worldsim::decode_header(contents->records.front().payload);
  if (!header) {
    out.error = path + ": " + header.status().message();
    return out;
  }
  const std::string configs = legged::config_dir("");
  auto field = legged::FieldModel::load(configs + "/field.yaml");
  auto robot = legged::RobotModel::load(configs + "/robot.yaml");
  if (!field || !robot) {
    out.error = "cannot load " + configs + "/field.yaml or robot.yaml";
    return out;
  }
  legged::worldsim::PhysicsDef physics;
  physics.legs_move_bodies = header->legs;
  legged::worldsim::World world(legged::worldsim::WorldDef{*field, *robot, physics, header->seed});
  const auto t2 = Clock::now();
  auto replayed = legged::worldsim::replay_journal(path, *contents, *header, &world);
  const auto t3 = Clock::now();
  if (!replayed) {
    out.error = replayed.status().message();
    return out;
  }
  out.ok = true;
  out.read_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.replay_ms = std::chrono::duration<double, std::milli>(t3 - t2).count();
  out.ticks = replayed->tick_records;
  out.bytes = contents->valid_bytes;
  out.final_hash = world.state_hash();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string half = "600", seed = "1", camera = "blobs", dir, journal;
  int pairs = 1, domain = 165;
  bool json_out = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "error: journal_replay: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--half") {
      half = value("--half");
    } else if (a == "--seed") {
      seed = value("--seed");
    } else if (a == "--camera") {
      camera = value("--camera");
      if (camera != "blobs" && camera != "image") return fail("--camera: '" + camera + "' is not blobs or image", 2);
    } else if (a == "--pairs") {
      pairs = std::atoi(value("--pairs").c_str());
      if (pairs < 1 || pairs > 20) return fail("--pairs: must be 1..20", 2);
    } else if (a == "--domain") {
      domain = std::atoi(value("--domain").c_str());
      if (domain < 0 || domain > 232) return fail("--domain: must be 0..232", 2);
    } else if (a == "--dir") {
      dir = value("--dir");
    } else if (a == "--journal") {
      journal = value("--journal");
    } else if (a == "--json") {
      json_out = true;
    } else if (a == "--help" || a == "-h") {
      std::puts(
          "journal_replay [--half S] [--seed N] [--camera blobs|image] [--pairs N] [--domain D] [--dir DIR] [--json]:\n"
          "plays N pairs of matches over DDS without and with worldsim --journal (ticks/s of each), then\n"
          "replays the last journal into a fresh World (replay time).\n"
          "journal_replay --journal FILE [--json]: only the replay of FILE");
      return 0;
    } else {
      return fail("unknown argument '" + a + "' (see --help)", 2);
    }
  }
  nlohmann::json report;
  if (journal.empty()) {
    if (dir.empty()) dir = "/tmp/legged-journal-replay-" + std::to_string(getpid());
    std::filesystem::create_directories(dir);
    journal = dir + "/worldsim.journal";
    std::vector<MatchRun> plain, journaled;
    for (int p = 0; p < pairs; ++p) {
      for (int with = 0; with < 2; ++with) {
        const MatchRun run = play(LEGGED_BIN_DIR, dir, half, seed, camera, domain, with ? journal : "");
        if (!run.ok) return fail("a match failed (logs in " + dir + ")", 1);
        std::printf("match %d %s journal: %.0f ticks, %.0f ticks/s (world %.1f us/tick, journal %.1f us/tick)\n",
                    2 * p + with + 1, with ? "with" : "without", run.ticks, 1e6 / run.us_per_tick,
                    run.world_us_per_tick, run.journal_us_per_tick);
        (with ? journaled : plain).push_back(run);
      }
    }
    auto mean = [](const std::vector<MatchRun>& runs, double MatchRun::*field) {
      double s = 0;
      for (const MatchRun& r : runs) s += r.*field;
      return s / runs.size();
    };
    // The machine is shared: another process's load slows a match. The
    // best match of each kind is the least disturbed; the mean is reported
    // too.
    auto best = [](const std::vector<MatchRun>& runs) {
      double b = 1e300;
      for (const MatchRun& r : runs) b = std::min(b, r.us_per_tick);
      return 1e6 / b;
    };
    const double plain_tps = best(plain), journal_tps = best(journaled);
    const double plain_mean = 1e6 / mean(plain, &MatchRun::us_per_tick);
    const double journal_mean = 1e6 / mean(journaled, &MatchRun::us_per_tick);
    const double cost = 100.0 * (plain_tps - journal_tps) / plain_tps;
    const double cost_mean = 100.0 * (plain_mean - journal_mean) / plain_mean;
    const double journal_us = mean(journaled, &MatchRun::journal_us_per_tick);
    const double us_per_tick = mean(journaled, &MatchRun::us_per_tick);
    bool same = true;
    for (const MatchRun& r : plain) same = same && r.truth_hash == plain.front().truth_hash;
    for (const MatchRun& r : journaled) same = same && r.truth_hash == plain.front().truth_hash;
    std::printf("ticks/s (best match of each kind): %.0f without, %.0f with the journal: %.1f %% cost (target <= 5 %%); "
                "means %.0f and %.0f: %.1f %%\n",
                plain_tps, journal_tps, cost, plain_mean, journal_mean, cost_mean);
    std::printf("journal writes %.1f us of %.0f us per tick (%.1f %%); truth_hash %s\n", journal_us, us_per_tick,
                100.0 * journal_us / us_per_tick, same ? "the same in every match" : "DIFFERS between matches");
    report["ticks_per_s_without_journal"] = plain_tps;
    report["ticks_per_s_with_journal"] = journal_tps;
    report["journaling_cost_percent"] = cost;
    report["ticks_per_s_without_journal_mean"] = plain_mean;
    report["ticks_per_s_with_journal_mean"] = journal_mean;
    report["journaling_cost_percent_of_means"] = cost_mean;
    report["journal_us_per_tick"] = journal_us;
    report["journal_share_of_tick_percent"] = 100.0 * journal_us / us_per_tick;
    report["same_truth_hash"] = same;
    report["pairs"] = pairs;
    report["camera"] = camera;
    report["half_s"] = std::stod(half);
  }
  const ReplayRun r = replay(journal);
  if (!r.ok) return fail(r.error, 1);
  std::printf("replay: %lld tick records, %.1f MB (%.0f bytes/tick): read %.0f ms, replay %.0f ms = %.0f us/tick "
              "(target < 5 s for a full match)\n",
              static_cast<long long>(r.ticks), r.bytes / 1e6, static_cast<double>(r.bytes) / r.ticks, r.read_ms,
              r.replay_ms, 1e3 * r.replay_ms / r.ticks);
  report["journal"] = journal;
  report["tick_records"] = r.ticks;
  report["journal_bytes"] = r.bytes;
  report["bytes_per_tick"] = static_cast<double>(r.bytes) / r.ticks;
  report["read_ms"] = r.read_ms;
  report["replay_ms"] = r.replay_ms;
  report["read_and_replay_s"] = (r.read_ms + r.replay_ms) / 1e3;
  if (json_out) std::printf("%s\n", report.dump().c_str());
  return 0;
}
