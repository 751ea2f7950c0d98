// The match-throughput benchmark: plays a full-length match in lockstep
// with the real processes over DDS (six robots; blob camera by default, the
// mode of its target; --camera image runs the whole vision) and reports
// ticks per second, the speed-up over real time, and where a tick's wall
// time goes (the world's own work, waiting for the referee, waiting for the
// robots, and the robots' mean brain cycle).
//
//   build/bin/match_throughput [--half 600] [--seed 1] [--legs on|off] [--camera blobs|image]
//                              [--teamcomm on|off] [--json]
//
// --legs is passed to `legged match` (worldsim --legs): on, the default,
// moves bodies by their leg frames; off, by the walk request directly.
// --teamcomm is passed to `legged match` (robot --teamcomm, docs/teamcomm.md).
//
// Target: at least 1000 ticks/s (40x real time) on a 2-core machine; the
// tool exits 1 when it is missed (--no-targets: report only).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "launch/eval/target_sheet.h"

namespace {
constexpr double kTargetTicksPerS = 1000.0;
}  // namespace

int main(int argc, char** argv) {
  std::string half = "600", seed = "1", legs = "on", camera = "blobs", teamcomm = "on";
  legged::launch::ReportOptions report_options;
  CLI::App app{
      "plays a full match over DDS and reports ticks/s (camera default blobs, the target's mode); exits 1 when\n"
      "the target of at least 1000 ticks/s is missed",
      "match_throughput"};
  app.add_option("--half", half, "seconds per half")->capture_default_str();
  app.add_option("--seed", seed, "match seed")->capture_default_str();
  app.add_option("--legs", legs, "worldsim --legs: on or off")->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  app.add_option("--camera", camera, "blobs or image")->check(CLI::IsMember({"blobs", "image"}))->capture_default_str();
  app.add_option("--teamcomm", teamcomm, "robot --teamcomm: on or off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  legged::launch::add_report_options(app, &report_options);
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  const std::string result = "/tmp/legged-match-throughput-" + std::to_string(getpid()) + ".json";
  const std::string legged = std::string(LEGGED_BIN_DIR) + "/legged";
  std::vector<std::string> args = {legged, "match", "--half", half, "--seed", seed, "--camera", camera,
                                   "--legs", legs, "--teamcomm", teamcomm, "--quiet", "--result", result};
  std::vector<char*> cargs;
  for (auto& s : args) cargs.push_back(s.data());
  cargs.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(cargs[0], cargs.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "error: match_throughput: the match failed (exit %d)\n", WEXITSTATUS(status));
    return 1;
  }
  std::ifstream in(result);
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded()) return 1;
  const double ticks = r["ticks"].get<double>();
  const double wall = r["wall_s"].get<double>();
  const auto& t = r["timing"];
  nlohmann::json report{{"camera", camera},
                        {"legs", legs},
                        {"teamcomm", teamcomm},
                        {"ticks", ticks},
                        {"wall_s", wall},
                        {"ticks_per_s", ticks / wall},
                        {"speedup_vs_realtime", ticks * 0.04 / wall},
                        {"world_us_per_tick", t.value("world_us_per_tick", 0.0)},
                        {"referee_wait_us_per_tick", t.value("referee_wait_us_per_tick", 0.0)},
                        {"robot_wait_us_per_tick", t.value("robot_wait_us_per_tick", 0.0)},
                        {"robot_brain_us_per_cycle", t["robot_brain_us_per_cycle"]},
                        {"score", r["score"]}};
  std::printf("match throughput: %.0f ticks in %.1f s wall = %.0f ticks/s (%.1fx real time)\n", ticks, wall,
              ticks / wall, ticks * 0.04 / wall);
  std::printf("per tick: world %.1f us, waiting for referee %.1f us, waiting for robots %.1f us\n",
              report["world_us_per_tick"].get<double>(), report["referee_wait_us_per_tick"].get<double>(),
              report["robot_wait_us_per_tick"].get<double>());
  std::printf("robot brain cycle (us): %s\n", t["robot_brain_us_per_cycle"].dump().c_str());
  legged::launch::TargetSheet targets;
  targets.add({"ticks_per_s", ticks / wall, legged::launch::TargetBound::kAtLeast, kTargetTicksPerS, 0.0,
               legged::launch::TargetUnit::kCount, ""});
  targets.print(stdout);
  std::remove(result.c_str());
  return legged::launch::finish_report(targets, std::move(report), report_options);
}
