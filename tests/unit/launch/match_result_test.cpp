#include "launch/match_result.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

namespace legged::launch {
namespace {

using nlohmann::json;

MatchFacts facts() {
  MatchFacts f;
  f.home = "unsw";
  f.away = "cmu";
  f.camera = "blobs";
  f.seed = 7;
  f.half_s = 30;
  f.domain = 190;
  f.secure = true;
  f.wall_s = 12.5;
  f.processes = {{"worldsim", 10, 0, 0, 0}, {"robot blue-2", 17, 0, 0, 1}};
  RestartRecord r;
  r.process = "robot blue-2";
  r.tick = 350;
  r.exit_code = 128 + SIGKILL;
  r.term_signal = SIGKILL;
  r.wall_s = 1.1;
  r.restarted = true;
  r.incarnation = 1;
  r.backoff_ms = 100;
  r.restarted_wall_s = 1.2;
  r.lost_command_id = "supervisor/blue-2/1";
  r.lost_answered = true;
  r.returned_tick = 357;
  r.returned_wall_s = 3.1;
  r.answered_after_s = 2.0;
  f.restarts = {r};
  FaultRecord k;
  k.fault = Fault{FaultKind::kKill, "blue-2", 300, 0, "--kill"};
  k.at_tick_seen = 300;
  k.wall_s = 1.08;
  FaultRecord z;
  z.fault = Fault{FaultKind::kFreeze, "red-1", 900000, 500, "--freeze"};
  f.faults = {k, z};
  return f;
}

json referee_file(const char* status) {
  return {{"home", "unsw"},   {"away", "cmu"},       {"score", {2, 1}}, {"status", status},
          {"ticks", 1600},    {"events", json::array({{{"tick", 0}, {"type", "kickoff"}}})},
          {"commands", json::array()}, {"truth_hash", "abc"}};
}

TEST(MatchResult, AFinishedMatchIsTheRefereesResultPlusTheSupervisorsRecord) {
  MatchFacts f = facts();
  f.finished = true;
  const json r = assemble_result(referee_file("finished"), f);
  EXPECT_EQ(r["status"], "finished");
  EXPECT_EQ(r["result_source"], "referee");
  EXPECT_EQ(r["score"], json({2, 1}));
  EXPECT_EQ(r["truth_hash"], "abc");
  EXPECT_FALSE(r.contains("aborted_reason"));
  EXPECT_FALSE(r.contains("failed_process"));
  ASSERT_EQ(r["processes"].size(), 2u);
  EXPECT_EQ(r["processes"][1], json({{"name", "robot blue-2"}, {"pid", 17}, {"exit_code", 0}, {"restarts", 1}}));
  ASSERT_EQ(r["restarts"].size(), 1u);
  const json& x = r["restarts"][0];
  EXPECT_EQ(x["process"], "robot blue-2");
  EXPECT_EQ(x["answered_after_s"], 2.0);
  EXPECT_EQ(x["tick"], 350);
  EXPECT_EQ(x["signal"], 9);
  EXPECT_FALSE(x.contains("exit_code"));
  EXPECT_EQ(x["how"], "killed by signal 9 (SIGKILL)");
  EXPECT_EQ(x["restarted"], true);
  EXPECT_EQ(x["incarnation"], 1);
  EXPECT_EQ(x["returned_tick"], 357);
  EXPECT_EQ(x["lost_command_id"], "supervisor/blue-2/1");
  ASSERT_EQ(r["faults"].size(), 2u);
  EXPECT_EQ(r["faults"][0], json({{"kind", "kill"}, {"process", "blue-2"}, {"tick", 300}, {"origin", "--kill"},
                                  {"at_tick_seen", 300}, {"wall_s", 1.08}}));
  EXPECT_EQ(r["faults"][1]["kind"], "freeze");
  EXPECT_TRUE(r["faults"][1]["at_tick_seen"].is_null()) << "a fault that never fired says so";
  EXPECT_EQ(r["faults"][1]["freeze_ms"], 500);
  EXPECT_EQ(r["supervisor"], json({{"restart", "on-failure"}, {"max_restarts", 3}, {"restart_backoff_ms", 100}}));
  EXPECT_EQ(r["domain"], 190);
  EXPECT_EQ(r["secure"], true);
  EXPECT_EQ(r["wall_s"], 12.5);
}

TEST(MatchResult, FreshStartsAreListedOnlyWhenThereWereAny) {
  MatchFacts f = facts();
  f.finished = true;
  EXPECT_FALSE(assemble_result(referee_file("finished"), f).contains("fresh_starts"));
  f.fresh_starts = {{"worldsim", "exited with code 1", 61.5}, {"robot blue-3", "exited with code 1", 83.0}};
  const json r = assemble_result(referee_file("finished"), f);
  ASSERT_EQ(r["fresh_starts"].size(), 2u);
  EXPECT_EQ(r["fresh_starts"][0], json({{"process", "worldsim"}, {"how", "exited with code 1"}, {"wall_s", 61.5}}));
  EXPECT_EQ(r["fresh_starts"][1]["process"], "robot blue-3");
}

TEST(MatchResult, AnAbortedMatchKeepsTheRefereesStoppedRecord) {
  MatchFacts f = facts();
  f.aborted_reason = "robot blue-2 exited with code 3 at tick 40; not restarted: restart limit 3 reached";
  f.failed_process = "robot blue-2";
  const json r = assemble_result(referee_file("stopped"), f);
  EXPECT_EQ(r["status"], "aborted");
  EXPECT_EQ(r["referee_status"], "stopped");
  EXPECT_EQ(r["aborted_reason"], f.aborted_reason);
  EXPECT_EQ(r["failed_process"], "robot blue-2");
  EXPECT_EQ(r["score"], json({2, 1}));
  EXPECT_EQ(r["events"].size(), 1u);
  EXPECT_EQ(r["result_source"], "referee");
}

TEST(MatchResult, WithoutTheRefereesFileTheMonitorsRecordIsUsed) {
  MatchFacts f = facts();
  f.aborted_reason = "interrupted";
  GameState g;
  g.tick = 812;
  g.revision = 40;
  g.state = PlayState::kPlaying;
  g.teams[0].score = 1;
  g.teams[1].score = 3;
  f.latest_game = g;
  f.events = {{0, "", RefereeEventType::kKickoff, true, "red kicks off", {}},
              {400, "supervisor/blue-2/1", RefereeEventType::kApplied, true, "blue-2 lost", {4}},
              {401, "", RefereeEventType::kRobotLost, true, "blue-2 lost: ...", {4}},
              {500, "x", RefereeEventType::kRejected, false, "no", {}}};
  for (const json& referee : {json(), json::parse("not json", nullptr, false), json{{"half", 1}}}) {
    const json r = assemble_result(referee, f);
    EXPECT_EQ(r["status"], "aborted");
    EXPECT_EQ(r["result_source"], "monitor");
    EXPECT_EQ(r["aborted_reason"], "interrupted");
    EXPECT_TRUE(r["failed_process"].is_null());
    EXPECT_FALSE(r.contains("referee_status"));
    EXPECT_EQ(r["score"], json({1, 3}));
    EXPECT_EQ(r["ticks"], 813);
    EXPECT_EQ(r["home"], "unsw");
    EXPECT_EQ(r["seed"], 7);
    EXPECT_TRUE(r["truth_hash"].is_null());
    EXPECT_EQ(r["last_game_state"]["state"], "playing");
    ASSERT_EQ(r["events"].size(), 2u);
    EXPECT_EQ(r["events"][1]["type"], "robot_lost");
    EXPECT_EQ(r["events"][1]["robots"], json({4}));
    ASSERT_EQ(r["commands"].size(), 2u);
    EXPECT_EQ(r["commands"][0]["type"], "applied");
    EXPECT_EQ(r["commands"][0]["command_id"], "supervisor/blue-2/1");
    EXPECT_EQ(r["commands"][1]["type"], "rejected");
    EXPECT_EQ(r["restarts"].size(), 1u);
  }
}

TEST(MatchResult, BeforeAnyGameStateTheScoreIsNil) {
  MatchFacts f = facts();
  f.aborted_reason = "interrupted";
  const json r = assemble_result(json(), f);
  EXPECT_EQ(r["score"], json({0, 0}));
  EXPECT_EQ(r["ticks"], 0);
  EXPECT_FALSE(r.contains("last_game_state"));
}

TEST(MatchResult, ARestartThatDidNotHappenSaysWhy) {
  RestartRecord r;
  r.process = "referee";
  r.tick = 10;
  r.exit_code = 3;
  r.why_not = "--restart never";
  const json j = restart_json(r);
  EXPECT_EQ(j["exit_code"], 3);
  EXPECT_FALSE(j.contains("signal"));
  EXPECT_EQ(j["restarted"], false);
  EXPECT_EQ(j["why_not"], "--restart never");
  EXPECT_FALSE(j.contains("incarnation"));
  EXPECT_FALSE(j.contains("lost_command_id"));
}

TEST(MatchResult, WritesAtomicallyAndLeavesNoTemporaryFile) {
  const std::string dir = ::testing::TempDir() + "/match_result_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/sub/r.json";
  ASSERT_TRUE(write_file_atomically(path, "{\"a\": 1}\n").ok());
  ASSERT_TRUE(write_file_atomically(path, "{\"a\": 2}\n").ok());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "{\"a\": 2}\n");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/sub")) {
    ++files;
    EXPECT_EQ(e.path().filename(), "r.json");
  }
  EXPECT_EQ(files, 1);
  const Status bad = write_file_atomically("/proc/no/such/r.json", "x");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.message().rfind("--result: cannot write ", 0), 0u) << bad.message();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace legged::launch
