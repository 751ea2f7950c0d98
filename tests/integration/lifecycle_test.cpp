// Process lifecycle: killing the launcher leaves no child behind; Ctrl-C
// (SIGINT) stops the whole match; a second robot with the same team and
// player is refused.
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// Waits until `parent` has at least `n` children; returns them.
std::vector<pid_t> wait_for_children(pid_t parent, size_t n, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<pid_t> kids;
  while (std::chrono::steady_clock::now() < deadline) {
    kids = children_of(parent);
    if (kids.size() >= n) return kids;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return kids;
}

bool all_gone(const std::vector<pid_t>& pids, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    bool any = false;
    for (pid_t p : pids) any = any || pid_alive(p);
    if (!any) return true;
    std::this_thread::sleep_for(milliseconds(50));
  }
  return false;
}

TEST(Lifecycle, KillingTheLauncherLeavesNoOrphan) {
  const std::string dir = fresh_dir("orphans");
  const pid_t launcher = start_binary({"legged", "match", "--half", "600", "--domain", std::to_string(test_domain(4)),
                                       "--result", dir + "/r.json", "--quiet"},
                                      dir + "/launcher.log");
  const std::vector<pid_t> kids = wait_for_children(launcher, 8, seconds(30));
  ASSERT_EQ(kids.size(), 8u) << "the launcher did not start worldsim, referee and six robots";
  std::this_thread::sleep_for(seconds(2));  // let the match get going
  kill(launcher, SIGKILL);
  EXPECT_EQ(wait_pid(launcher, seconds(10)), 128 + SIGKILL);
  EXPECT_TRUE(all_gone(kids, seconds(15))) << "a child of the killed launcher survived";
}

TEST(Lifecycle, InterruptStopsEveryProcessAndFailsTheRun) {
  const std::string dir = fresh_dir("interrupt");
  const pid_t launcher = start_binary({"legged", "match", "--half", "600", "--domain", std::to_string(test_domain(5)),
                                       "--result", dir + "/r.json", "--quiet"},
                                      dir + "/launcher.log");
  const std::vector<pid_t> kids = wait_for_children(launcher, 8, seconds(30));
  ASSERT_EQ(kids.size(), 8u);
  std::this_thread::sleep_for(seconds(2));
  kill(launcher, SIGINT);
  EXPECT_EQ(wait_pid(launcher, seconds(30)), 1);
  EXPECT_TRUE(all_gone(kids, seconds(5)));
  std::ifstream err(dir + "/launcher.log.err");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("error: match: interrupted"), std::string::npos) << text;
}

TEST(Lifecycle, SecondRobotWithTheSameTeamAndPlayerIsRefused) {
  const std::string dir = fresh_dir("duplicate");
  const std::string domain = std::to_string(test_domain(6));
  const pid_t first = start_binary({"robot", "--team", "red", "--player", "2", "--domain", domain}, dir + "/first.log");
  std::this_thread::sleep_for(seconds(2));
  const RunResult second = run_binary({"robot", "--team", "red", "--player", "2", "--domain", domain}, seconds(30));
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("error: robot red-2: a robot red-2 is already running on domain " + domain),
            std::string::npos)
      << second.err;
  EXPECT_TRUE(pid_alive(first)) << "the first robot must keep running";
  // Another player on the same domain is welcome.
  const pid_t other = start_binary({"robot", "--team", "red", "--player", "3", "--domain", domain}, dir + "/other.log");
  std::this_thread::sleep_for(seconds(2));
  EXPECT_TRUE(pid_alive(other));
  kill(first, SIGTERM);
  kill(other, SIGTERM);
  EXPECT_EQ(wait_pid(first, seconds(10)), 0);
  EXPECT_EQ(wait_pid(other, seconds(10)), 0);
}

}  // namespace
}  // namespace legged::itest
