// `legged scenario` itself over the real processes: bad files refused
// before anything runs, a failing scenario's report (exit 1, JUnit, JSON,
// the kept result and log), a trigger that never fires failing at its
// timeout, and the same file giving the same match twice.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/integration/process_runner.h"
#include "tests/integration/security_support.h"

namespace legged::itest {
namespace {

using std::chrono::seconds;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

nlohmann::json last_json_line(const std::string& out) {
  const size_t end = out.find_last_not_of('\n');
  const size_t start = end == std::string::npos ? std::string::npos : out.rfind('\n', end);
  return nlohmann::json::parse(out.substr(start == std::string::npos ? 0 : start + 1), nullptr, false);
}

const char* kFailing = R"(name: expects a goal that never came
match: {half_s: 20, seed: 3, camera: blobs}
steps:
  - name: too early
    at_tick: 10
    expect:
      - state: ready
      - score: [1, 0]
)";

TEST(Scenario, BadFilesAreRefusedWithTheirLineBeforeAnythingRuns) {
  const std::string dir = fresh_dir("scenario_bad");
  const std::string good = write(dir, "good.yaml", "name: g\nsteps: [{at_tick: 1}]\n");
  const std::string bad = write(dir, "bad.yaml", "name: b\nsteps:\n  - at_tick: 1\n    expect: [{scroe: [1, 0]}]\n");
  RunResult r = run_binary({"legged", "scenario", good, bad, "--out", dir + "/out"}, seconds(30));
  expect_bad_input(r, bad + ":4: steps[0].expect.scroe: unknown condition");
  EXPECT_EQ(r.err.find("PASS"), std::string::npos) << "the good file ran: " << r.err;
  const std::string in_process =
      write(dir, "ip.yaml", "name: i\nmatch: {in_process: true}\nsteps:\n  - do: [{stop: worldsim, ms: 10}]\n");
  expect_bad_input(run_binary({"legged", "scenario", in_process}, seconds(30)),
                   in_process + ":4: kill, restart and stop need processes");
  expect_bad_input(run_binary({"legged", "scenario", dir + "/absent.yaml"}, seconds(30)),
                   dir + "/absent.yaml:1: cannot read the file");
  expect_bad_input(run_binary({"legged", "ref", "--domain", "1", "place", "ball", "1"}, seconds(30)),
                   "place takes ball X_M Y_M");
}

TEST(Scenario, AFailingScenarioExitsOneWithJUnitJsonAndItsKeptFiles) {
  const std::string dir = fresh_dir("scenario_fail");
  const std::string file = write(dir, "early.yaml", kFailing);
  const std::string junit = dir + "/report.xml";
  RunResult r = run_binary({"legged", "scenario", file, "--junit", junit, "--json", "--out", dir + "/out", "--domain",
                            std::to_string(test_domain(0))},
                           seconds(120));
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const std::string where = file + ":8: tick 10: too early: expected score 1-0, seen score 0-0";
  EXPECT_NE(r.err.find("FAIL expects a goal that never came: " + where), std::string::npos) << r.err;
  const std::string xml = read(junit);
  EXPECT_NE(xml.find("<testsuite name=\"legged scenario\" tests=\"1\" failures=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"" + where + "\""), std::string::npos) << xml;
  // stdout is the reports only: one object for the scenario, one for the suite.
  std::istringstream lines(r.out);
  int objects = 0;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_FALSE(nlohmann::json::parse(line, nullptr, false).is_discarded()) << "not JSON on stdout: " << line;
    ++objects;
  }
  EXPECT_EQ(objects, 2);
  const nlohmann::json suite = last_json_line(r.out);
  ASSERT_FALSE(suite.is_discarded()) << r.out;
  EXPECT_EQ(suite["failed"], 1);
  ASSERT_EQ(suite["scenarios"].size(), 1u);
  const nlohmann::json& one = suite["scenarios"][0];
  EXPECT_EQ(one["failure"]["line"], 8);
  EXPECT_EQ(one["failure"]["tick"], 10);
  EXPECT_TRUE(std::filesystem::exists(one["result"].get<std::string>()));
  EXPECT_TRUE(std::filesystem::exists(one["log"].get<std::string>()));
  const nlohmann::json result = read_json(one["result"].get<std::string>());
  EXPECT_EQ(result["status"], "finished");  // the scenario ended the match itself
}

TEST(Scenario, ATriggerThatNeverFiresFailsAtItsTimeout) {
  const std::string dir = fresh_dir("scenario_timeout");
  const std::string file = write(dir, "never.yaml",
                                 "name: waits for a state that never comes\nmatch: {half_s: 60, camera: blobs}\n"
                                 "steps:\n  - when: [{state: finished}]\n    timeout_s: 4\n");
  RunResult r = run_binary({"legged", "scenario", file, "--out", dir + "/out", "--domain",
                            std::to_string(test_domain(1))},
                           seconds(120));
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(file + ":4: tick 99: step 1: timed out after 100 ticks waiting for state finished, seen state"),
            std::string::npos)
      << r.err;
}

TEST(Scenario, AScenarioPastItsWallTimeoutFailsAndAbortsTheMatch) {
  const std::string dir = fresh_dir("scenario_wall");
  const std::string file = write(dir, "stuck.yaml",
                                 "name: paused for ever\nmatch: {half_s: 60, camera: blobs}\nwall_timeout_s: 4\n"
                                 "steps:\n  - when: [{state: playing}]\n    do: [{pause: true}]\n"
                                 "  - when: [{paused: false}]\n    timeout_s: 3600\n");
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r = run_binary({"legged", "scenario", file, "--out", dir + "/out", "--domain",
                            std::to_string(test_domain(4))},
                           seconds(60));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(file + ":7: tick "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("step 2: wall timeout after 4 s: still waiting for its trigger"), std::string::npos) << r.err;
  EXPECT_LT(wall_s, 30.0);
  EXPECT_EQ(read_json(dir + "/out/stuck.result.json")["status"], "aborted");
}

const char* kPlacedPenalisedWaitedFor = R"(name: placed, penalised, waited for
match: {half_s: 30, seed: 4, camera: blobs}
steps:
  - when: [{state: playing}]
    do:
      - ref: penalize red 3
      - place_ball: [0.4, -0.3]
  - when: [{distance: {from: red-2, to: ball, below_m: 0.25}}]
    timeout_s: 20
    do:
      - ref: goal blue
  - after_s: 2
)";

TEST(Scenario, TheSameFileGivesTheSameMatch) {
  const std::string dir = fresh_dir("scenario_twice");
  const std::string file = write(dir, "twice.yaml", kPlacedPenalisedWaitedFor);
  nlohmann::json results[2];
  for (int run = 0; run < 2; ++run) {
    const std::string out = dir + "/out" + std::to_string(run);
    RunResult r = run_binary({"legged", "scenario", file, "--keep", "--json", "--out", out, "--domain",
                              std::to_string(test_domain(2 + run))},
                             seconds(180));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    results[run] = read_json(out + "/twice.result.json");
  }
  EXPECT_EQ(results[0]["truth_hash"], results[1]["truth_hash"]);
  EXPECT_EQ(results[0]["ticks"], results[1]["ticks"]);
  EXPECT_EQ(results[0]["events"], results[1]["events"]);
  EXPECT_EQ(results[0]["score"], (nlohmann::json{0, 1}));
}

// With DDS-Security (--secure) the launcher and its probe are identity
// "scenario": they gate the referee, give its commands and read the truth
// the conditions check, and the gated secure match is the plain one.
TEST(Scenario, ASecureScenarioIsThePlainOnesMatch) {
  const std::string dir = fresh_dir("scenario_secure");
  const std::string keys = dir + "/keys";
  make_keys(keys);
  const std::string file = write(dir, "twice.yaml", kPlacedPenalisedWaitedFor);
  nlohmann::json results[2];
  for (int secure = 0; secure < 2; ++secure) {
    const std::string out = dir + "/out" + std::to_string(secure);
    std::vector<std::string> argv{"legged", "scenario", file, "--keep", "--out", out, "--domain",
                                  std::to_string(test_domain(5 + secure))};
    if (secure) argv.insert(argv.end(), {"--secure", "--keys-dir", keys});
    RunResult r = run_binary(argv, seconds(180));
    ASSERT_EQ(r.exit_code, 0) << (secure ? "secure: " : "plain: ") << r.err;
    results[secure] = read_json(out + "/twice.result.json");
    ASSERT_FALSE(results[secure].is_discarded());
  }
  EXPECT_EQ(results[0]["truth_hash"], results[1]["truth_hash"]);
  EXPECT_EQ(results[0]["events"], results[1]["events"]);
  EXPECT_EQ(results[0]["commands"], results[1]["commands"]);
  EXPECT_EQ(results[1]["score"], (nlohmann::json{0, 1}));
  EXPECT_EQ(results[0]["secure"], false);
  EXPECT_EQ(results[1]["secure"], true);
}

// match.in_process: the same scenario on the lockstep engine in this
// process is the gated DDS match, operator commands and all.
TEST(Scenario, InProcessIsTheSameMatchAsOverDds) {
  const std::string dir = fresh_dir("scenario_in_process");
  const std::string steps = R"(steps:
  - when: [{state: playing}]
    do:
      - ref: penalize red 3
      - place_ball: [0.4, -0.3]
      - place_robot: {robot: blue-2, x_m: -0.5, y_m: 0.2, heading_rad: 1.0}
  - after_s: 1
    do:
      - pause: true
  - after_s: 1
    expect: [{paused: true}, {penalized: red-3}]
    do:
      - resume: true
      - ref: goal blue
  - after_s: 2
    expect: [{score: [0, 1]}]
)";
  // The same file name in both: command ids derive from it.
  std::filesystem::create_directories(dir + "/dds");
  std::filesystem::create_directories(dir + "/one");
  const std::string dds = write(dir + "/dds", "s.yaml", "name: s\nmatch: {half_s: 30, seed: 4, camera: blobs}\n" + steps);
  const std::string one = write(dir + "/one", "s.yaml",
                                "name: s\nmatch: {half_s: 30, seed: 4, camera: blobs, in_process: true}\n" + steps);
  RunResult r = run_binary({"legged", "scenario", dds, "--keep", "--out", dir + "/dds/out", "--domain",
                            std::to_string(test_domain(4))},
                           seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_binary({"legged", "scenario", one, "--keep", "--out", dir + "/one/out"}, seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = read_json(dir + "/dds/out/s.result.json");
  const nlohmann::json b = read_json(dir + "/one/out/s.result.json");
  ASSERT_FALSE(a.is_discarded());
  ASSERT_FALSE(b.is_discarded());
  EXPECT_EQ(b["engine"], "in-process");
  EXPECT_EQ(a["truth_hash"], b["truth_hash"]);
  EXPECT_EQ(a["ticks"], b["ticks"]);
  EXPECT_EQ(a["events"], b["events"]);
  EXPECT_EQ(a["commands"], b["commands"]);
  EXPECT_GE(a["commands"].size(), 5u) << a["commands"].dump();
}

}  // namespace
}  // namespace legged::itest
