// `legged ref` against a running match (legged match --manual --half 60): every
// command is answered by the referee over DDS; applied ones change the
// game, rejected ones exit 1 with the reason, bad arguments exit 2, and the
// result JSON records the goals and the decisions.
#include <signal.h>

#include <gtest/gtest.h>

#include <set>
#include <thread>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using std::chrono::seconds;

class RefCommand : public ::testing::Test {
 protected:
  // `legged ref --domain D --json <args>`; the parsed last line in *json.
  RunResult ref(std::vector<std::string> args, nlohmann::json* json = nullptr, const std::string& timeout_s = "20") {
    std::vector<std::string> argv{"legged", "ref", "--domain", std::to_string(domain_), "--timeout-s", timeout_s,
                                  "--json"};
    argv.insert(argv.end(), args.begin(), args.end());
    RunResult r = run_binary(argv, seconds(60));
    if (json) {
      const size_t end = r.out.find_last_not_of('\n');
      const size_t start = end == std::string::npos ? std::string::npos : r.out.rfind('\n', end);
      *json = nlohmann::json::parse(r.out.substr(start == std::string::npos ? 0 : start + 1), nullptr, false);
    }
    return r;
  }

  int domain_ = test_domain(8);
};

TEST_F(RefCommand, InjectedCommandsAreAnsweredAppliedOnceAndRecorded) {
  const std::string dir = fresh_dir("ref_command");
  const pid_t match = start_binary({"legged", "match", "--half", "60", "--manual", "--seed", "5", "--domain",
                                    std::to_string(domain_), "--result", dir + "/result.json", "--quiet"},
                                   dir + "/launcher.log");

  // Bad arguments never reach the referee.
  EXPECT_EQ(ref({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(ref({"penalize", "red", "7"}).exit_code, 2);
  EXPECT_EQ(ref({"state", "halftime"}).exit_code, 2);

  // The referee answers once it is up; the match waits in INITIAL.
  nlohmann::json j;
  RunResult r = ref({"status"}, &j, "60");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("applied: initial"), std::string::npos) << r.out;
  EXPECT_EQ(j["type"], "applied");
  ASSERT_TRUE(j.contains("game")) << r.out;
  EXPECT_EQ(j["game"]["state"], "initial");

  // Illegal in this state: rejected with the reason, exit 1.
  r = ref({"state", "playing"}, &j);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(j["type"], "rejected");
  EXPECT_NE(j["detail"].get<std::string>().find("illegal in this state"), std::string::npos) << j;
  EXPECT_NE(r.err.find("error: ref:"), std::string::npos) << r.err;
  // Unknown robot: the referee knows the team names.
  r = ref({"penalize", "nosuchteam", "2"}, &j);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(j["detail"].get<std::string>().find("unknown robot"), std::string::npos) << j;

  r = ref({"state", "ready"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // READY and SET run out by themselves (3 s simulated).
  bool playing = false;
  for (int i = 0; i < 40 && !playing; ++i) {
    r = ref({"status"}, &j);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    playing = j.contains("game") && j["game"]["state"] == "playing";
    if (!playing) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_TRUE(playing) << "the match never reached PLAYING: " << r.out;

  r = ref({"pause"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = ref({"status"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(j["game"]["paused"].get<bool>()) << j;
  // A real goal may have sent the game back to READY before the pause:
  // the referee moves it on by hand (legal while paused).
  if (j["game"]["state"] == "ready") {
    ASSERT_EQ(ref({"state", "set"}).exit_code, 0);
  }
  if (j["game"]["state"] != "playing") {
    ASSERT_EQ(ref({"state", "playing"}).exit_code, 0);
  }
  const double clock = j["game"]["half_remaining_s"].get<double>();
  std::this_thread::sleep_for(seconds(1));
  r = ref({"status"}, &j);
  EXPECT_DOUBLE_EQ(j["game"]["half_remaining_s"].get<double>(), clock) << "the clock ran while paused";

  r = ref({"penalize", "red", "2", "--reason", "test push"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(j["robots"], nlohmann::json::array({1}));
  r = ref({"status"}, &j);
  EXPECT_TRUE(j["game"]["teams"][0]["penalized"][1].get<bool>()) << j;
  EXPECT_EQ(ref({"penalize", "red", "2"}).exit_code, 1);  // already penalized
  ASSERT_EQ(ref({"unpenalize", "unsw", "2"}).exit_code, 0);

  // A goal by the referee, sent twice with one id: counted once.
  r = ref({"--id", "itest-goal-1", "goal", "blue"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const int goal_tick = j["tick"].get<int>();
  r = ref({"--id", "itest-goal-1", "goal", "blue"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(j["tick"].get<int>(), goal_tick) << "a resend must get the original answer";

  ASSERT_EQ(ref({"resume"}).exit_code, 0);
  r = ref({"state", "finished"}, &j);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  ASSERT_EQ(wait_pid(match, seconds(60)), 0) << "legged match did not finish cleanly; see " << dir << "/launcher.log";
  // No referee any more: the CLI gives up after its timeout.
  r = ref({"status"}, nullptr, "1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error: ref: no referee answered within 1 s"), std::string::npos) << r.err;

  const nlohmann::json res = read_json(dir + "/result.json");
  ASSERT_FALSE(res.is_discarded());
  EXPECT_EQ(res["status"], "finished");
  EXPECT_GE(res["score"][1].get<int>(), 1);
  int referee_goals = 0;
  std::set<std::string> types;
  for (const auto& e : res["events"]) {
    types.insert(e["type"].get<std::string>());
    if (e["type"] == "goal" && e["detail"].get<std::string>().find("referee") != std::string::npos) ++referee_goals;
  }
  EXPECT_EQ(referee_goals, 1);
  for (const char* t : {"paused", "resumed", "penalized", "unpenalized", "goal", "state", "finished"}) {
    EXPECT_TRUE(types.count(t)) << "no " << t << " event";
  }
  int applied = 0, rejected = 0;
  for (const auto& c : res["commands"]) (c["type"] == "applied" ? applied : rejected)++;
  EXPECT_GE(rejected, 3);  // state playing, unknown team, second penalize
  EXPECT_GE(applied, 10);
}

}  // namespace
}  // namespace legged::itest
