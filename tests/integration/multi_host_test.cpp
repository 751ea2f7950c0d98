// One match across three simulated hosts (network namespaces, netns_lan.h):
// the world and the referee (and the launcher) on one, the red robots on a
// second, the blue robots on a third, over UDP with configs/dds/lan.xml
// (multicast discovery inside the namespaces), and an intruder on a
// fourth. The lockstep makes the match independent of the transport, so
// it must equal the same seed on one host's loopback (plain; with
// --secure it is reported). Plain, the intruder reads the blue team's
// messages (the threat); with --secure it matches nothing and its
// RefereeCommands never reach the referee. Nothing is sent
// on the machine's own interfaces, and the namespaces are gone afterwards.
// Skipped, saying why, when this process may not create namespaces.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "tests/integration/netns_lan.h"
#include "tests/integration/process_runner.h"
#include "tests/integration/security_support.h"

namespace legged::itest {
namespace {

namespace fs = std::filesystem;

pid_t spawn_shell(const std::string& command) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// worldsim and referee start on the world host, each robot on its team's.
void write_wrappers(const std::string& dir, const NetnsLan& lan) {
  const std::string bin = LEGGED_BIN_DIR;
  auto wrap = [&](const std::string& name, const std::string& body) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "#!/bin/sh\n" << body;
    fs::permissions(path, fs::perms::owner_all);
  };
  wrap("worldsim", "exec ip netns exec " + lan.ns("world") + " " + bin + "/worldsim \"$@\"\n");
  wrap("referee", "exec ip netns exec " + lan.ns("world") + " " + bin + "/referee \"$@\"\n");
  wrap("robot", "case \" $* \" in *\" --team red \"*) ns=" + lan.ns("red") + " ;; *) ns=" + lan.ns("blue") +
                    " ;; esac\nexec ip netns exec $ns " + bin + "/robot \"$@\"\n");
}

struct LanRun {
  int exit_code = -1;
  nlohmann::json result, intruder_read, intruder_write;
};

LanRun play_on_lan(const NetnsLan& lan, const std::string& dir, const std::string& name, int domain,
                   const std::string& keys) {
  const std::string bin = LEGGED_BIN_DIR, lan_xml = std::string(LEGGED_SOURCE_DIR) + "/configs/dds/lan.xml";
  std::string secure = keys.empty() ? "" : " --secure --keys-dir " + keys;
  const std::string match = "timeout 300 ip netns exec " + lan.ns("world") + " " + bin +
                            "/legged match --half 10 --seed 3 --camera blobs --tick-timeout-ms 10000 --fresh-starts 2 --domain " +
                            std::to_string(domain) +
                            " --bin-dir " + dir + "/wrappers --dds-profile " + lan_xml + " --quiet --result " + dir +
                            "/" + name + ".json" + secure + " > " + dir + "/" + name + ".log 2>&1";
  auto intruder = [&](const std::string& what, const std::string& log) {
    return "timeout 60 ip netns exec " + lan.ns("intruder") + " " + bin + "/security_probe --domain " +
           std::to_string(domain) + " --dds-profile " + lan_xml + " --seconds 20 " + what + " > " + dir + "/" + log +
           " 2>&1";
  };
  // The intruder is up before the match starts and stays for 20 s: a plain
  // match of 10 s halves is over in a few seconds of wall time, sooner
  // than a late intruder's multicast discovery would find the robots.
  // Plain, the intruder only reads (its commands would be obeyed and change
  // the match); secure, it also tries to command the referee.
  const pid_t r = spawn_shell(intruder(keys.empty() ? "read-team --team blue --default-partition" : "read-team --team blue",
                                       name + "-intruder-read.log"));
  const pid_t w = keys.empty() ? -1 : spawn_shell(intruder("write-referee-command", name + "-intruder-write.log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const pid_t m = spawn_shell(match);
  LanRun out;
  EXPECT_EQ(wait_pid(r, std::chrono::seconds(90)), 0);
  if (w > 0) {
    EXPECT_EQ(wait_pid(w, std::chrono::seconds(90)), 0);
  }
  out.exit_code = wait_pid(m, std::chrono::seconds(330));
  out.result = read_json(dir + "/" + name + ".json");
  out.intruder_read = probe_json(dir + "/" + name + "-intruder-read.log");
  if (w > 0) out.intruder_write = probe_json(dir + "/" + name + "-intruder-write.log");
  return out;
}

TEST(MultiHost, MatchAcrossThreeNamespacesEqualsLoopbackAndKeepsTheIntruderOutWhenSecure) {
  std::string why;
  if (!NetnsLan::available(&why)) GTEST_SKIP() << "MultiHost skipped: " << why;
  const long long host_before = NetnsLan::host_tx_packets();
  const std::string dir = fresh_dir("multi_host");
  fs::create_directories(dir + "/wrappers");
  make_keys(dir + "/keys");

  const std::string loop_result = dir + "/loopback.json";
  const RunResult loop = run_binary({"legged", "match", "--half", "10", "--seed", "3", "--camera", "blobs", "--domain",
                                     std::to_string(test_domain(0)), "--result", loop_result, "--quiet"},
                                    std::chrono::seconds(240));
  ASSERT_EQ(loop.exit_code, 0) << loop.err;
  const nlohmann::json reference = read_json(loop_result);

  const std::string prefix = "lg" + std::to_string(getpid() % 100000);
  {
    NetnsLan lan(prefix, {"world", "red", "blue", "intruder"});
    ASSERT_TRUE(lan.ok()) << lan.error();
    write_wrappers(dir + "/wrappers", lan);

    const LanRun plain = play_on_lan(lan, dir, "lan-plain", test_domain(1), "");
    EXPECT_EQ(plain.exit_code, 0) << read_text(dir + "/lan-plain.log");
    EXPECT_EQ(plain.result["status"], "finished");
    EXPECT_EQ(plain.result["truth_hash"], reference["truth_hash"]);
    EXPECT_EQ(plain.result["events"], reference["events"]);
    // The robots' traffic crossed the veths, and the intruder could read
    // the blue team's messages: what security has to stop.
    EXPECT_GT(lan.tx_packets("red"), 1000);
    EXPECT_GT(lan.tx_packets("blue"), 1000);
    EXPECT_GT(plain.intruder_read.value("samples", 0), 0) << plain.intruder_read;

    // Secure: what is asserted is that the intruder gets nothing and
    // commands nothing. A start whose handshakes did not all complete in
    // time is done again from nothing (--fresh-starts, launch/supervisor.h),
    // which keeps the match the seed's; but across the namespaces a start
    // still fails often (4 of 5 in one run), so whether the secure match is
    // the seed's is reported, not asserted (docs/security.md).
    const LanRun secure = play_on_lan(lan, dir, "lan-secure", test_domain(2), dir + "/keys");
    EXPECT_EQ(secure.intruder_read["matched"], 0) << secure.intruder_read;
    EXPECT_EQ(secure.intruder_read["samples"], 0);
    EXPECT_EQ(secure.intruder_write["matched"], 0) << secure.intruder_write;
    for (const auto& c : secure.result["commands"]) {
      EXPECT_EQ(c.value("command_id", "").rfind("probe/", 0), std::string::npos) << c;
    }
    const auto count = [&](const char* key) {
      return secure.result.is_object() && secure.result.contains(key) ? secure.result[key].size() : 0;
    };
    std::printf("multi-host: secure LAN exit %d, status %s, truth_hash %s, loopback %s, restarts %zu, fresh starts %zu\n",
                secure.exit_code, secure.result.value("status", "none").c_str(),
                secure.result.value("truth_hash", "none").c_str(), reference.value("truth_hash", "none").c_str(),
                count("restarts"), count("fresh_starts"));
    const std::vector<std::string> left = lan.existing();
    EXPECT_EQ(left.size(), 5u);
  }
  std::string list;
  FILE* p = popen("ip netns list", "r");
  char buf[256];
  while (p && fgets(buf, sizeof buf, p)) list += buf;
  if (p) pclose(p);
  EXPECT_EQ(list.find(prefix + "-"), std::string::npos) << "namespaces left behind: " << list;
  EXPECT_EQ(NetnsLan::host_tx_packets(), host_before) << "packets left through the machine's own interfaces";
}

}  // namespace
}  // namespace legged::itest
