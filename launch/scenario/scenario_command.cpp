#include "launch/scenario/scenario_command.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <fstream>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "common/dds/security_identity.h"
#include "common/dds/shutdown.h"
#include "launch/command_configs.h"
#include "launch/match_command.h"
#include "launch/scenario/scenario_driver.h"
#include "launch/scenario/scenario_in_process.h"
#include "launch/scenario/scenario_parse.h"
#include "launch/scenario/scenario_report.h"

namespace legged::launch {

using namespace scenario;
using Clock = std::chrono::steady_clock;

void add_scenario_options(CLI::App& sub, ScenarioOptions& o) {
  sub.description(
      "run scenario tests: each YAML file sets up a match, drives the referee, injects faults and\n"
      "asserts what must happen, over the real processes (format: docs/scenarios.md)\n"
      "  exit: 0 every scenario passed, 1 one failed, 2 a bad file (error: FILE:LINE: what)");
  sub.add_option("files", o.files, "scenario files (tests/scenarios/*.yaml)")->required();
  sub.add_option("--junit", o.junit_path, "write JUnit XML here (one testcase per scenario)");
  sub.add_flag("--json", o.json, "print one JSON object per scenario, and last one for the suite");
  sub.add_option("--out", o.out_dir,
                  "where a failed scenario's match result and log are kept (default: scenario-results/ beside\n"
                  "--junit's file, else results/scenarios)");
  sub.add_flag("--keep", o.keep, "keep the result and log of passed scenarios too");
  sub.add_flag("--verbose", o.verbose, "show each match's progress line");
  sub.add_option("--domain", o.domain_id, "DDS domain id 0..232 for every match (default: one picked per scenario)");
  add_config_dir_option(sub, &o.config_dir);
  sub.add_option("--dds-profile", o.dds_profile, "DDS XML profile (default: configs/dds/loopback.xml)");
  sub.add_option("--bin-dir", o.bin_dir, "run worldsim, referee and robot from here (default: beside legged)");
  dds::add_secure_options(sub, o.security);
}

namespace {

// Plays the match; stdout carries only the scenario reports, so the
// match's own lines go to stderr.
int run_match_on_stderr(const MatchOptions& m) {
  std::fflush(stdout);
  const int saved_stdout = dup(STDOUT_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  const int code = run_match(m);
  std::fflush(stdout);
  if (saved_stdout >= 0) {
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
  }
  return code;
}

// The verdict and the kept files of a scenario whose match has ended.
template <typename Driver>
ScenarioOutcome finish(const Driver& driver, const ScenarioOptions& o, const MatchOptions& m, ScenarioOutcome out,
                       Clock::time_point t0) {
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  out.ticks = driver.last_tick();
  out.steps_done = driver.timeline().steps_done();
  out.failure = driver.failure();
  if (!out.failure && !driver.timeline().finished()) {
    Failure f = driver.timeline().waiting(driver.last_tick());
    f.message = "the match ended (exit " + std::to_string(out.match_exit_code) + ") before the step was done: " +
                f.message;
    out.failure = f;
  }
  if (!out.failure && out.match_exit_code != cli::kExitOk) {
    out.failure = Failure{0, driver.last_tick(), "end",
                          "the match did not end cleanly (legged match exit " + std::to_string(out.match_exit_code) +
                              "; see the result)"};
  }
  out.passed = !out.failure;
  const std::filesystem::path result(m.result_path);
  if (out.passed && !o.keep) {
    std::error_code ec;
    std::filesystem::remove(m.result_path, ec);
    std::filesystem::remove(m.log_path, ec);
    std::filesystem::remove_all(result.parent_path() / (result.stem().string() + ".logs"), ec);
  } else {
    out.result_path = m.result_path;
    out.log_path = m.log_path;
  }
  return out;
}

// A scenario on the lockstep engine in this process (match.in_process).
struct InProcessRun {
  const InProcessScenario& scenario;
  const Timeline& timeline() const { return scenario.timeline(); }
  int64_t last_tick() const { return scenario.last_tick(); }
  std::optional<Failure> failure() const { return scenario.timeline().failure(); }
};

ScenarioOutcome run_in_process(const Scenario& sc, const ScenarioOptions& o, MatchOptions m, ScenarioOutcome out,
                               Clock::time_point t0) {
  InProcessScenario driver(sc);
  m.in_process = true;
  m.in_process_orders = [&driver](const engine::OrderView& v) { return driver.orders(v); };
  out.match_exit_code = run_match_on_stderr(m);
  return finish(InProcessRun{driver}, o, m, std::move(out), t0);
}

ScenarioOutcome run_one(const Scenario& sc, const ScenarioOptions& o, int index) {
  ScenarioOutcome out;
  out.file = sc.file;
  out.name = sc.name;
  out.steps = sc.steps.size();
  const std::string stem = std::filesystem::path(sc.file).stem().string();
  MatchOptions m;
  m.home = sc.match.home;
  m.away = sc.match.away;
  m.half_s = sc.match.half_s;
  m.seed = sc.match.seed;
  m.camera = sc.match.camera;
  m.legs = sc.match.legs;
  m.teamcomm = sc.match.teamcomm;
  m.restart = sc.match.restart;
  m.manual = sc.match.manual;
  m.quiet = !o.verbose;
  m.config_dir = o.config_dir;
  m.dds_profile = o.dds_profile;
  m.bin_dir = o.bin_dir;
  m.security = o.security;
  m.identity = dds::SecurityIdentity::scenario().name();
  m.result_path = o.out_dir + "/" + stem + ".result.json";
  m.log_path = o.out_dir + "/" + stem + ".log.jsonl";
  m.domain_id = o.domain_id != -1 ? o.domain_id : 1 + static_cast<int>((getpid() + 7 * index) % 200);
  const auto t0 = Clock::now();
  if (sc.match.in_process) return run_in_process(sc, o, std::move(m), std::move(out), t0);
  auto probe = ScenarioProbe::create(m.domain_id, m.dds_profile);
  if (!probe) {
    out.failure = Failure{0, -1, "setup", "cannot join DDS domain " + std::to_string(m.domain_id) + ": " +
                                              probe.status().message()};
    return out;
  }
  ScenarioDriver driver(sc, std::move(*probe));
  m.driver = &driver;
  out.match_exit_code = run_match_on_stderr(m);
  return finish(driver, o, m, std::move(out), t0);
}

}  // namespace

int run_scenarios(ScenarioOptions o) {
  dds::install_shutdown_handlers();
  std::vector<Scenario> scenarios;
  for (const std::string& f : o.files) {
    auto sc = load_scenario(f);
    if (!sc) return cli::fail(sc.status());
    scenarios.push_back(std::move(*sc));
  }
  if (o.out_dir.empty()) {
    o.out_dir = o.junit_path.empty()
                    ? "results/scenarios"
                    : (std::filesystem::path(o.junit_path).parent_path() / "scenario-results").string();
  }
  o.config_dir = config_dir(o.config_dir);
  if (o.dds_profile.empty()) o.dds_profile = dds::default_profile_path(o.config_dir);
  if (o.domain_id != -1) {
    if (Status s = dds::check_domain_id(o.domain_id); !s.ok()) return cli::fail(s);
  }
  // Before any scenario's probe joins the domain: its participant is
  // created before the match configures the launcher, with these keys.
  if (Status s = dds::configure_launcher_security(&o.security, o.config_dir, dds::SecurityIdentity::scenario());
      !s.ok()) {
    return cli::fail(s);
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return cli::fail("--out: cannot create " + o.out_dir + ": " + ec.message());

  const auto t0 = Clock::now();
  std::vector<ScenarioOutcome> outcomes;
  for (size_t i = 0; i < scenarios.size() && !dds::shutdown_requested(); ++i) {
    ScenarioOutcome r = run_one(scenarios[i], o, static_cast<int>(i));
    if (r.passed) {
      std::fprintf(stderr, "PASS %s (%s, %.1f s, %lld ticks)\n", r.name.c_str(), r.file.c_str(), r.wall_s,
                   static_cast<long long>(r.ticks));
    } else {
      std::fprintf(stderr, "FAIL %s: %s\n", r.name.c_str(), failure_text(r).c_str());
      std::fprintf(stderr, "     kept: %s, %s\n", r.result_path.c_str(), r.log_path.c_str());
    }
    if (o.json) std::printf("%s\n", outcome_json(r).dump().c_str());
    std::fflush(stdout);
    outcomes.push_back(std::move(r));
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  int failed = 0;
  for (const auto& r : outcomes) failed += r.passed ? 0 : 1;
  failed += static_cast<int>(scenarios.size() - outcomes.size());  // interrupted
  if (!o.junit_path.empty()) {
    std::ofstream x(o.junit_path);
    x << junit_xml("legged scenario", outcomes);
    if (!x) return cli::fail("--junit: cannot write " + o.junit_path, cli::kExitFailed);
  }
  std::fprintf(stderr, "scenarios: %zu passed, %d failed, %.1f s wall\n", outcomes.size() - (failed - (scenarios.size() - outcomes.size())),
               failed, wall_s);
  if (o.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& r : outcomes) all.push_back(outcome_json(r));
    std::printf("%s\n", nlohmann::json{{"scenarios", all},
                                        {"passed", static_cast<int>(scenarios.size()) - failed},
                                        {"failed", failed},
                                        {"wall_s", wall_s}}
                            .dump()
                            .c_str());
  }
  return failed == 0 ? cli::kExitOk : cli::kExitFailed;
}

}  // namespace legged::launch
