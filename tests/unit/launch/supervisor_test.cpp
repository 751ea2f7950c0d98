// The supervisor over stand-in processes (small shell scripts, no match):
// who is restarted with which arguments, after which back-off, and when the
// match is aborted. The monitor joins an otherwise idle DDS domain, so no
// GameState arrives and no fault fires: every failure is before tick 0, so
// the tests of losses turn fresh starts off (max_fresh_starts = 0).
#include "launch/supervisor.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"

namespace legged::launch {
namespace {

using std::chrono::milliseconds;

class SupervisorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ::testing::TempDir() + "/supervisor_" + std::to_string(getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    monitor_ = std::make_unique<MatchMonitor>(231, dds::default_profile_path(config_dir()), "home", "away", 60.0,
                                              false);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A process that appends its arguments to <name>.args, then runs `body`.
  SupervisedProcess process(const std::string& name, const std::string& label, const std::string& body,
                            bool robot = false) {
    const std::string script = dir_ + "/" + name + ".sh";
    std::ofstream(script) << "#!/bin/sh\necho \"$*\" >> " << dir_ << "/" << name << ".args\n" << body << "\n";
    std::filesystem::permissions(script, std::filesystem::perms::owner_all);
    SupervisedProcess p;
    p.name = name;
    p.label = label;
    p.argv = {script, "--first"};
    if (!robot) p.restart_args = {"--resume"};
    p.log_path = dir_ + "/" + name + ".log";
    p.robot = robot;
    p.team = "blue";
    p.player = 2;
    return p;
  }

  std::vector<std::string> args_of(const std::string& name) {
    std::ifstream in(dir_ + "/" + name + ".args");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }

  Supervisor::State run(Supervisor& s, milliseconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (s.step() == Supervisor::State::kPlaying && std::chrono::steady_clock::now() < end) {
      monitor_->poll();
      std::this_thread::sleep_for(milliseconds(10));
    }
    return s.state();
  }

  std::string dir_;
  std::unique_ptr<MatchMonitor> monitor_;
  ChildProcesses procs_;
};

TEST_F(SupervisorTest, TheRefereeEndingCleanlyEndsTheMatchAndCleanExitsAreLeftAlone) {
  SupervisorOptions o;
  o.max_fresh_starts = 0;
  Supervisor s(procs_, *monitor_, o,
               {process("worldsim", "worldsim", "exit 0"), process("referee", "referee", "sleep 0.3; exit 0")}, {},
               std::chrono::steady_clock::now());
  ASSERT_TRUE(s.start_all().ok());
  EXPECT_EQ(run(s, milliseconds(5000)), Supervisor::State::kRefereeDone);
  EXPECT_TRUE(s.finish(milliseconds(2000)));
  EXPECT_TRUE(s.restarts().empty());
  EXPECT_EQ(args_of("worldsim").size(), 1u) << "a clean exit is not restarted";
  EXPECT_TRUE(s.all_ended_cleanly());
  const auto p = s.processes();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "worldsim");
  EXPECT_EQ(p[0].exit_code, 0);
  EXPECT_EQ(p[1].restarts, 0);
}

TEST_F(SupervisorTest, AFailingProcessIsRestartedWithResumeUntilTheLimitThenTheMatchAborts) {
  SupervisorOptions o;
  o.max_fresh_starts = 0;
  o.policy = {RestartMode::kOnFailure, 2, 20};
  const auto start = std::chrono::steady_clock::now();
  Supervisor s(procs_, *monitor_, o,
               {process("worldsim", "worldsim", "exit 3"), process("referee", "referee", "sleep 30")}, {}, start);
  ASSERT_TRUE(s.start_all().ok());
  EXPECT_EQ(run(s, milliseconds(10000)), Supervisor::State::kAborted);
  procs_.stop_all(milliseconds(2000));
  EXPECT_EQ(s.failed_process(), "worldsim");
  EXPECT_NE(s.aborted_reason().find("worldsim exited with code 3"), std::string::npos) << s.aborted_reason();
  EXPECT_NE(s.aborted_reason().find("restart limit 2 reached"), std::string::npos) << s.aborted_reason();
  const auto args = args_of("worldsim");
  ASSERT_EQ(args.size(), 3u);
  EXPECT_EQ(args[0], "--first");
  EXPECT_EQ(args[1], "--first --resume --incarnation 1");
  EXPECT_EQ(args[2], "--first --resume --incarnation 2");
  ASSERT_EQ(s.restarts().size(), 3u);
  EXPECT_TRUE(s.restarts()[0].restarted);
  EXPECT_EQ(s.restarts()[0].backoff_ms, 20);
  EXPECT_EQ(s.restarts()[1].backoff_ms, 40);
  EXPECT_FALSE(s.restarts()[2].restarted);
  EXPECT_EQ(s.restarts()[2].why_not, "restart limit 2 reached");
  for (const RestartRecord& r : s.restarts()) {
    EXPECT_EQ(r.process, "worldsim");
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.term_signal, 0);
    EXPECT_EQ(r.tick, -1);  // no GameState seen
  }
  // The second restart waited its doubled back-off after the second death.
  ASSERT_TRUE(s.restarts()[1].restarted_wall_s.has_value());
  EXPECT_GE(*s.restarts()[1].restarted_wall_s - s.restarts()[1].wall_s, 0.040);
  // The log holds every incarnation, each after its marker.
  std::ifstream log(dir_ + "/worldsim.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("=== legged match: restart 2 of worldsim"), std::string::npos) << text;
  EXPECT_NE(s.failed_log_tail().find("restart 2 of worldsim"), std::string::npos) << s.failed_log_tail();
}

TEST_F(SupervisorTest, ARestartedRobotGetsItsIncarnationAndItsLossIsKept) {
  SupervisorOptions o;
  o.max_fresh_starts = 0;
  o.policy = {RestartMode::kOnFailure, 3, 0};
  // Killed by a signal the first time, then it runs.
  const std::string body = "[ -e " + dir_ + "/once ] && exec sleep 30\ntouch " + dir_ + "/once\nkill -9 $$";
  Supervisor s(procs_, *monitor_, o,
               {process("referee", "referee", "sleep 30"), process("blue-2", "robot blue-2", body, true)}, {},
               std::chrono::steady_clock::now());
  ASSERT_TRUE(s.start_all().ok());
  const auto end = std::chrono::steady_clock::now() + milliseconds(5000);
  while (args_of("blue-2").size() < 2 && std::chrono::steady_clock::now() < end) {
    ASSERT_EQ(s.step(), Supervisor::State::kPlaying);
    std::this_thread::sleep_for(milliseconds(10));
  }
  const auto args = args_of("blue-2");
  ASSERT_EQ(args.size(), 2u);
  EXPECT_EQ(args[1], "--first --incarnation 1");
  ASSERT_EQ(s.restarts().size(), 1u);
  const RestartRecord& r = s.restarts()[0];
  EXPECT_EQ(r.process, "robot blue-2");
  EXPECT_EQ(r.term_signal, 9);
  EXPECT_TRUE(r.restarted);
  EXPECT_EQ(r.lost_command_id, "supervisor/blue-2/1");
  EXPECT_FALSE(r.lost_answered);  // no referee on this domain to answer
  s.abort("interrupted", "");
  procs_.stop_all(milliseconds(2000));
  EXPECT_EQ(s.state(), Supervisor::State::kAborted);
  EXPECT_EQ(s.failed_process(), "");
}

TEST_F(SupervisorTest, RestartNeverAbortsAtTheFirstFailure) {
  SupervisorOptions o;
  o.max_fresh_starts = 0;
  o.policy = {RestartMode::kNever, 3, 0};
  Supervisor s(procs_, *monitor_, o,
               {process("referee", "referee", "sleep 30"), process("red-1", "robot red-1", "exit 1", true)}, {},
               std::chrono::steady_clock::now());
  ASSERT_TRUE(s.start_all().ok());
  EXPECT_EQ(run(s, milliseconds(5000)), Supervisor::State::kAborted);
  procs_.stop_all(milliseconds(2000));
  EXPECT_EQ(s.failed_process(), "robot red-1");
  EXPECT_NE(s.aborted_reason().find("--restart never"), std::string::npos) << s.aborted_reason();
  EXPECT_EQ(args_of("red-1").size(), 1u);
}

TEST_F(SupervisorTest, NoTickForTheStallLimitAbortsTheMatch) {
  SupervisorOptions o;
  o.max_fresh_starts = 0;
  o.stall_limit = milliseconds(300);
  Supervisor s(procs_, *monitor_, o, {process("referee", "referee", "sleep 30")}, {},
               std::chrono::steady_clock::now());
  ASSERT_TRUE(s.start_all().ok());
  EXPECT_EQ(run(s, milliseconds(5000)), Supervisor::State::kAborted);
  procs_.stop_all(milliseconds(2000));
  EXPECT_NE(s.aborted_reason().find("no progress"), std::string::npos) << s.aborted_reason();
  EXPECT_EQ(s.failed_process(), "");
}

TEST_F(SupervisorTest, AStartThatFailsBeforeTickZeroStartsEveryProcessAgainFromNothing) {
  SupervisorOptions o;
  o.policy = {RestartMode::kOnFailure, 3, 0};
  o.max_fresh_starts = 2;
  // The world fails its first start (as when not every process answered its
  // handshake in time), then runs. It fails only once the others have written
  // their first arguments: else the fresh start could stop one before it did.
  const std::string world = "[ -e " + dir_ + "/once ] && exec sleep 30\n" +
                            "until [ -s " + dir_ + "/referee.args ] && [ -s " + dir_ + "/blue-2.args ]; do sleep 0.01; done\n" +
                            "touch " + dir_ + "/once\nexit 1";
  Supervisor s(procs_, *monitor_, o,
               {process("worldsim", "worldsim", world), process("referee", "referee", "sleep 30"),
                process("blue-2", "robot blue-2", "sleep 30", true)},
               {}, std::chrono::steady_clock::now());
  ASSERT_TRUE(s.start_all().ok());
  const auto end = std::chrono::steady_clock::now() + milliseconds(8000);
  while ((args_of("referee").size() < 2 || args_of("blue-2").size() < 2) && std::chrono::steady_clock::now() < end) {
    ASSERT_EQ(s.step(), Supervisor::State::kPlaying);
    std::this_thread::sleep_for(milliseconds(10));
  }
  // Every process started twice with its first arguments: no --resume, no incarnation.
  for (const char* name : {"worldsim", "referee", "blue-2"}) {
    const auto args = args_of(name);
    ASSERT_EQ(args.size(), 2u) << name;
    EXPECT_EQ(args[0], "--first") << name;
    EXPECT_EQ(args[1], "--first") << name;
  }
  ASSERT_EQ(s.fresh_starts().size(), 1u);
  EXPECT_EQ(s.fresh_starts()[0].process, "worldsim");
  EXPECT_EQ(s.fresh_starts()[0].how, "exited with code 1");
  EXPECT_TRUE(s.restarts().empty());  // a fresh start is no loss
  std::ifstream log(dir_ + "/referee.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("=== legged match: fresh start 1 (worldsim exited with code 1 before tick 0) ==="),
            std::string::npos) << text;
  s.abort("interrupted", "");
  procs_.stop_all(milliseconds(2000));
}

TEST_F(SupervisorTest, FreshStartsAreBoundedAndNotForBadInputThenFailuresAreLosses) {
  SupervisorOptions o;
  o.policy = {RestartMode::kOnFailure, 1, 0};
  o.max_fresh_starts = 1;
  {
    Supervisor s(procs_, *monitor_, o, {process("worldsim", "worldsim", "exit 1"), process("referee", "referee", "sleep 30")},
                 {}, std::chrono::steady_clock::now());
    ASSERT_TRUE(s.start_all().ok());
    EXPECT_EQ(run(s, milliseconds(8000)), Supervisor::State::kAborted);
    procs_.stop_all(milliseconds(2000));
    EXPECT_EQ(s.fresh_starts().size(), 1u);
    // After the fresh start: one restart with --resume, then the limit.
    const auto args = args_of("worldsim");
    ASSERT_EQ(args.size(), 3u);
    EXPECT_EQ(args[1], "--first");
    EXPECT_EQ(args[2], "--first --resume --incarnation 1");
  }
  std::filesystem::remove(dir_ + "/worldsim.args");
  Supervisor bad(procs_, *monitor_, o, {process("worldsim", "worldsim", "exit 2"), process("referee", "referee", "sleep 30")},
                 {}, std::chrono::steady_clock::now());
  ASSERT_TRUE(bad.start_all().ok());
  EXPECT_EQ(run(bad, milliseconds(8000)), Supervisor::State::kAborted);
  procs_.stop_all(milliseconds(2000));
  EXPECT_TRUE(bad.fresh_starts().empty());
  EXPECT_EQ(args_of("worldsim").front(), "--first");
  EXPECT_EQ(args_of("worldsim").size(), 2u);  // the first start and one restart: no fresh start
}

}  // namespace
}  // namespace legged::launch
