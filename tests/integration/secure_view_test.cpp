// The live view of a secure match (docs/security.md, docs/viewer.md): the
// view's participant reads as the monitor identity, whichever identity its
// process holds, so `legged match --secure --view` (the launcher is the
// operator) and `legged view --secure` (the monitor) show the field.
#include <signal.h>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>
#include <thread>

#include "tests/integration/process_runner.h"
#include "tests/integration/security_support.h"
#include "tests/unit/launch/view/raw_client.h"

namespace legged::itest {
namespace {

using nlohmann::json;
using std::chrono::seconds;
using launch::view::test::RawClient;

// The port of the first "http://127.0.0.1:PORT/" in a log (start_binary's
// stderr, `<log>.err`), waiting up to `limit`; 0 if none.
int wait_for_view_port(const std::string& log_path, seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  const std::string marker = "http://127.0.0.1:";
  while (std::chrono::steady_clock::now() < until) {
    std::ifstream in(log_path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (const size_t at = text.find(marker); at != std::string::npos) return std::atoi(text.c_str() + at + marker.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

// The distinct ticks of the live frames with a world truth that the view
// at `port` sends within `limit` (stops at `enough`).
std::set<int64_t> ticks_with_truth(int port, seconds limit, size_t enough) {
  std::set<int64_t> ticks;
  RawClient c(port);
  if (!c.ok() || !c.upgrade("/ws/match")) return ticks;
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until && ticks.size() < enough) {
    const std::string text = c.read_frame(2000);
    if (text.empty()) continue;
    const json f = json::parse(text, nullptr, false);
    if (f.is_object() && f.value("kind", "") == "frame" && f.contains("truth") && f["truth"].is_object()) {
      ticks.insert(f.value("tick", int64_t{-1}));
    }
  }
  return ticks;
}

TEST(SecurityView, TheLaunchersLiveViewShowsASecureMatch) {
  const std::string dir = fresh_dir("secure_view_launcher");
  const std::string keys = dir + "/keys";
  make_keys(keys);
  const std::string log = dir + "/match.log";
  const pid_t pid = start_binary({"legged", "match", "--half", "20", "--seed", "3", "--camera", "blobs", "--domain",
                                  std::to_string(test_domain(0)), "--secure", "--keys-dir", keys, "--view",
                                  "--quiet", "--result", dir + "/r.json"},
                                 log);
  const int port = wait_for_view_port(log + ".err", seconds(30));
  ASSERT_GT(port, 0) << read_text(log + ".err");
  const std::set<int64_t> ticks = ticks_with_truth(port, seconds(60), 10);
  EXPECT_GE(ticks.size(), 10u) << read_text(log + ".err");
  EXPECT_EQ(wait_pid(pid, seconds(180)), 0) << read_text(log + ".err");
  const json result = read_json(dir + "/r.json");
  EXPECT_EQ(result["status"], "finished");
  EXPECT_EQ(result["secure"], true);
}

TEST(SecurityView, AViewOfItsOwnShowsASecureMatch) {
  const std::string dir = fresh_dir("secure_view_own");
  const std::string keys = dir + "/keys";
  make_keys(keys);
  const std::string domain = std::to_string(test_domain(1));
  const std::string view_log = dir + "/view.log";
  const pid_t view = start_binary({"legged", "view", "--domain", domain, "--secure", "--keys-dir", keys}, view_log);
  const int port = wait_for_view_port(view_log + ".err", seconds(30));
  ASSERT_GT(port, 0) << read_text(view_log + ".err");
  const std::string match_log = dir + "/match.log";
  const pid_t match = start_binary({"legged", "match", "--half", "20", "--seed", "3", "--camera", "blobs", "--domain",
                                    domain, "--secure", "--keys-dir", keys, "--quiet", "--result", dir + "/r.json"},
                                   match_log);
  const std::set<int64_t> ticks = ticks_with_truth(port, seconds(60), 10);
  EXPECT_GE(ticks.size(), 10u) << read_text(view_log + ".err") << read_text(match_log + ".err");
  EXPECT_EQ(wait_pid(match, seconds(180)), 0) << read_text(match_log + ".err");
  EXPECT_EQ(read_json(dir + "/r.json")["secure"], true);
  kill(view, SIGTERM);
  EXPECT_EQ(wait_pid(view, seconds(20)), 0) << read_text(view_log + ".err");
}

}  // namespace
}  // namespace legged::itest
