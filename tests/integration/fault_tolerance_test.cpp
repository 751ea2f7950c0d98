// Fault tolerance over the real processes (docs/reliability.md): a match
// survives the loss of any one process. A killed robot is restarted and
// returns; a killed referee or world is restarted, rebuilds its state from
// its journal, and the match is the undisturbed one (same score, events and
// truth hash); a frozen robot costs the world one bounded wait; a process
// that cannot be brought back ends the match as aborted with its record
// written; an operator command resent after a referee restart is answered
// as already applied.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kBlue2 = 4;
constexpr int kBlue3 = 5;

json play(const std::string& dir, const std::string& name, int seed, int slot, std::vector<std::string> extra = {},
          const std::string& half_s = "20") {
  const std::string result = dir + "/" + name + ".json";
  std::vector<std::string> argv = {"legged", "match", "--half", half_s, "--seed", std::to_string(seed), "--camera",
                                   "blobs", "--domain", std::to_string(test_domain(slot)), "--result", result,
                                   "--quiet"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = run_binary(argv, seconds(240));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return read_json(result);
}

std::vector<json> events_of(const json& result, const std::string& type) {
  std::vector<json> out;
  for (const json& e : result["events"]) {
    if (e["type"] == type) out.push_back(e);
  }
  return out;
}

// The undisturbed match for `seed`, played once per test process.
const json& undisturbed(int seed) {
  static std::map<int, json> cache;
  auto it = cache.find(seed);
  if (it == cache.end()) {
    const std::string dir = fresh_dir("undisturbed_" + std::to_string(seed));
    it = cache.emplace(seed, play(dir, "r", seed, 9)).first;
  }
  return it->second;
}

void expect_same_match(const json& a, const json& b) {
  ASSERT_FALSE(a.is_discarded());
  ASSERT_FALSE(b.is_discarded());
  EXPECT_EQ(a["status"], "finished");
  EXPECT_EQ(b["status"], "finished");
  EXPECT_EQ(a["score"], b["score"]);
  EXPECT_EQ(a["ticks"], b["ticks"]);
  EXPECT_EQ(a["events"], b["events"]);
  EXPECT_EQ(a["truth_hash"], b["truth_hash"]);
}

// The named child logs of the match `name` played in `dir`, for a failure message.
std::string logs_of(const std::string& dir, const std::string& name, std::initializer_list<const char*> files) {
  std::string out;
  for (const char* f : files) {
    std::ifstream in(dir + "/" + name + ".logs/" + f);
    out += std::string("--- ") + f + "\n" + std::string(std::istreambuf_iterator<char>(in), {});
  }
  return out;
}

const json* restart_of(const json& result, const std::string& process) {
  for (const json& r : result["restarts"]) {
    if (r["process"] == process) return &r;
  }
  return nullptr;
}

TEST(FaultTolerance, AKilledRobotIsRestartedReturnsAndTheMatchFinishes) {
  const std::string dir = fresh_dir("robot_kill");
  const json r = play(dir, "r", 5, 0, {"--kill", "blue-2@300"});
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["status"], "finished");
  const json* restart = restart_of(r, "robot blue-2");
  ASSERT_NE(restart, nullptr) << r["restarts"].dump();
  EXPECT_EQ((*restart)["signal"], SIGKILL);
  EXPECT_TRUE((*restart)["restarted"].get<bool>());
  const auto lost = events_of(r, "robot_lost");
  const auto back = events_of(r, "robot_returned");
  ASSERT_EQ(lost.size(), 1u) << r["events"].dump();
  ASSERT_EQ(back.size(), 1u) << r["events"].dump();
  EXPECT_EQ(lost[0]["robots"], json::array({kBlue2}));
  EXPECT_EQ(back[0]["robots"], json::array({kBlue2}));
  EXPECT_GE(lost[0]["tick"].get<int>(), 300);
  EXPECT_GT(back[0]["tick"].get<int>(), lost[0]["tick"].get<int>());
  EXPECT_NE(lost[0]["detail"].get<std::string>().find("SIGKILL"), std::string::npos) << lost[0].dump();
  // It answered again within 2 s of wall time of its death.
  ASSERT_TRUE((*restart).contains("answered_after_s")) << restart->dump();
  EXPECT_LT((*restart)["answered_after_s"].get<double>(), 2.0)
      << restart->dump() << "\n" << logs_of(dir, "r", {"robot-blue-2.log", "worldsim.log", "referee.log"});
  bool listed = false;
  for (const json& f : r["faults"]) listed = listed || (f["process"] == "blue-2" && f["kind"] == "kill");
  EXPECT_TRUE(listed) << r["faults"].dump();
}

TEST(FaultTolerance, AKilledRefereeResumesAndTheMatchIsTheUndisturbedOne) {
  const std::string dir = fresh_dir("referee_kill");
  const json r = play(dir, "r", 7, 1, {"--kill", "referee@400"});
  expect_same_match(undisturbed(7), r);
  const json* restart = restart_of(r, "referee");
  ASSERT_NE(restart, nullptr) << r["restarts"].dump();
  EXPECT_EQ((*restart)["signal"], SIGKILL);
}

TEST(FaultTolerance, AKilledWorldResumesAndTheMatchIsTheUndisturbedOne) {
  const std::string dir = fresh_dir("world_kill");
  const json r = play(dir, "r", 7, 2, {"--kill", "worldsim@600"});
  expect_same_match(undisturbed(7), r);
  const json* restart = restart_of(r, "worldsim");
  ASSERT_NE(restart, nullptr) << r["restarts"].dump();
  EXPECT_EQ((*restart)["signal"], SIGKILL);
}

TEST(FaultTolerance, TheWorldKeepsTickingWhileARobotIsStopped) {
  const std::string dir = fresh_dir("robot_freeze");
  // Stopped for 2.5 s of wall time, in 120 s halves (6,300 ticks). The
  // world gives up on it after --tick-timeout-ms (300 ms); its team's
  // messages are off, so its teammates do not wait for its report (1 s,
  // longer than the tick timeout: they would miss ticks too). For the rest
  // of the stop the world plays on at the blob camera's pace, far more than
  // the 25 missed ticks that make it inactive, and the match is still on
  // when it goes on. Longer stops: docs/reliability.md, "A robot stopped
  // for seconds".
  const json r = play(dir, "r", 5, 3, {"--freeze", "blue-3@200:2500", "--tick-timeout-ms", "300", "--teamcomm-away", "off"}, "120");
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["status"], "finished");
  const auto inactive = events_of(r, "robot_inactive");
  const auto active = events_of(r, "robot_active");
  ASSERT_EQ(inactive.size(), 1u) << r["events"].dump() << "\n" << logs_of(dir, "r", {"worldsim.log", "robot-blue-3.log"});
  ASSERT_EQ(active.size(), 1u) << r["events"].dump() << "\n" << logs_of(dir, "r", {"worldsim.log", "robot-blue-3.log"});
  EXPECT_EQ(inactive[0]["robots"], json::array({kBlue3}));
  EXPECT_EQ(active[0]["robots"], json::array({kBlue3}));
  // It missed many ticks while stopped, not just the one bounded wait.
  EXPECT_GT(r["missed_answers"][kBlue3].get<int>(), 100) << r["missed_answers"].dump();
  EXPECT_GT(active[0]["tick"].get<int>() - inactive[0]["tick"].get<int>(), 100);
  EXPECT_TRUE(r["restarts"].empty()) << r["restarts"].dump();  // stopped, not dead
}

// A bin dir whose robot fails every time it is restarted.
std::string bin_dir_with_a_robot_that_dies_on_restart(const std::string& dir) {
  const std::string bin = dir + "/bin";
  std::filesystem::create_directories(bin);
  for (const char* name : {"worldsim", "referee"}) {
    std::filesystem::create_symlink(std::string(LEGGED_BIN_DIR) + "/" + name, bin + "/" + name);
  }
  std::ofstream script(bin + "/robot");
  script << "#!/bin/sh\n"
            "for a in \"$@\"; do\n"
            "  case \"$prev\" in --incarnation) [ \"$a\" != 0 ] && { echo 'robot: broken on restart' >&2; exit 3; } ;; esac\n"
            "  prev=$a\n"
            "done\n"
            "exec " << LEGGED_BIN_DIR << "/robot \"$@\"\n";
  script.close();
  chmod((bin + "/robot").c_str(), 0755);
  return bin;
}

TEST(FaultTolerance, AProcessThatDiesOnEveryRestartAbortsTheMatchWithItsRecord) {
  const std::string dir = fresh_dir("unrecoverable");
  const std::string bin = bin_dir_with_a_robot_that_dies_on_restart(dir);
  const std::string result = dir + "/r.json";
  const pid_t launcher =
      start_binary({"legged", "match", "--half", "20", "--seed", "5", "--camera", "blobs", "--domain",
                    std::to_string(test_domain(4)), "--result", result, "--quiet", "--bin-dir", bin, "--kill",
                    "red-3@200", "--max-restarts", "2"},
                   dir + "/launcher.log");
  std::this_thread::sleep_for(seconds(1));
  const std::vector<pid_t> kids = children_of(launcher);
  EXPECT_EQ(wait_pid(launcher, seconds(120)), 1);
  const json r = read_json(result);
  ASSERT_FALSE(r.is_discarded()) << "no result file after an aborted match";
  EXPECT_EQ(r["status"], "aborted");
  EXPECT_NE(r["aborted_reason"].get<std::string>(), "");
  EXPECT_EQ(r["failed_process"], "robot red-3");
  EXPECT_TRUE(r.contains("score"));
  EXPECT_FALSE(r["events"].empty());  // the kick-off at least
  int restarts_of_red3 = 0;
  for (const json& x : r["restarts"]) restarts_of_red3 += x["process"] == "robot red-3" ? 1 : 0;
  EXPECT_EQ(restarts_of_red3, 3) << r["restarts"].dump();  // the kill and two failed restarts
  for (pid_t p : kids) EXPECT_FALSE(pid_alive(p)) << "process " << p << " was left behind";
}

TEST(FaultTolerance, AnOperatorCommandResentAfterARefereeRestartIsNotAppliedTwice) {
  const std::string dir = fresh_dir("resent_command");
  const std::string domain = std::to_string(test_domain(5));
  const std::string result = dir + "/r.json";
  // 180 s halves (9,000 ticks) at the blob camera's pace leave room for
  // the commands before and after the kill.
  const pid_t launcher = start_binary({"legged", "match", "--half", "180", "--seed", "5", "--camera", "blobs",
                                       "--domain", domain, "--result", result, "--quiet", "--kill", "referee@3000"},
                                      dir + "/launcher.log");
  auto ref = [&](std::vector<std::string> args) {
    std::vector<std::string> argv = {"legged", "ref", "--domain", domain, "--json", "--timeout-s", "20"};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_binary(argv, seconds(60));
  };
  auto answer_of = [](const RunResult& r) {
    const std::string& out = r.out;
    const size_t last = out.rfind('{');
    return last == std::string::npos ? json() : json::parse(out.substr(last), nullptr, false);
  };
  // Applied once, early.
  const RunResult first = ref({"--id", "operator-1", "penalize", "blue", "2", "--reason", "test of a resend"});
  ASSERT_EQ(first.exit_code, 0) << first.out << first.err;
  const json a = answer_of(first);
  ASSERT_FALSE(a.is_discarded()) << first.out;
  ASSERT_LT(a["tick"].get<int>(), 3000) << "applied after the referee's kill: the test proves nothing";
  // Wait until the restarted referee has rebuilt its state and goes on
  // (its log says so), while the launcher still runs the match.
  const std::string referee_log = dir + "/r.logs/referee.log";
  bool resumed = false;
  for (int i = 0; i < 600 && !resumed && pid_alive(launcher); ++i) {
    std::ifstream in(referee_log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    resumed = text.find("referee: resumed at tick") != std::string::npos;
    if (!resumed) std::this_thread::sleep_for(milliseconds(50));
  }
  ASSERT_TRUE(resumed) << "the referee was not restarted and resumed while the match ran";
  const RunResult again = ref({"--id", "operator-1", "penalize", "blue", "2", "--reason", "test of a resend"});
  EXPECT_EQ(again.exit_code, 0) << again.out << again.err;
  const json b = answer_of(again);
  EXPECT_EQ(b["type"], "applied");
  EXPECT_EQ(b["tick"], a["tick"]) << "the resend was applied again instead of answered";
  EXPECT_EQ(wait_pid(launcher, seconds(180)), 0);
  const json r = read_json(result);
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["status"], "finished");
  ASSERT_NE(restart_of(r, "referee"), nullptr) << r["restarts"].dump();
  int penalties = 0;
  for (const json& e : events_of(r, "penalized")) {
    penalties += e["detail"].get<std::string>().find("test of a resend") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(penalties, 1) << r["events"].dump();
  int commands = 0;
  for (const json& c : r["commands"]) commands += c["command_id"] == "operator-1" ? 1 : 0;
  EXPECT_EQ(commands, 1) << r["commands"].dump();
}

}  // namespace
}  // namespace legged::itest
