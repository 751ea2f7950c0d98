// Attacks on a match played with DDS-Security that must fail. While a
// secure match plays, intruders (security_probe) try to steer or read it:
//
// - with no certificate: publish `goal red` RefereeCommands and a forged
//   GameState, and read the blue team's messages: no secure participant
//   matches them;
// - with a certificate of another CA: publish RefereeCommands: unmatched;
// - with robot red-1's own identity: write a RefereeCommand (refused by
//   its permissions), write red-2's ActuatorCommand in red-2's partition
//   (refused) and in its own (accepted by DDS, dropped by the world: the
//   sample names another robot), read the blue team's messages (refused)
//   and, as the control that shows the probe can read, its own team's.
//
// The match must be exactly the undisturbed one (score, events,
// truth_hash), the referee must never have seen a probe's command, and a
// secure match must equal the same seed played plain.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <map>
#include <thread>

#include "tests/integration/process_runner.h"
#include "tests/integration/security_support.h"

namespace legged::itest {
namespace {

// Long enough that the probes, started a second after the kick-off, are
// all in the match while it plays.
constexpr const char* kHalfS = "45";

struct Probe {
  std::string name;
  std::vector<std::string> argv;
  pid_t pid = -1;
};

nlohmann::json play(const std::string& dir, const std::string& name, int domain, const std::string& keys) {
  std::vector<std::string> argv{"legged", "match", "--half", kHalfS, "--seed", "3", "--camera", "blobs",
                                "--domain", std::to_string(domain), "--result", dir + "/" + name + ".json", "--quiet"};
  if (!keys.empty()) {
    for (const std::string& s : {std::string("--secure"), std::string("--keys-dir"), keys}) argv.push_back(s);
  }
  const RunResult r = run_binary(argv, std::chrono::seconds(300));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_json(dir + "/" + name + ".json");
}

TEST(SecurityAttacks, IntrudersNeitherSteerNorReadASecureMatch) {
  const std::string dir = fresh_dir("sec_attacks");
  const std::string keys = dir + "/keys";
  make_keys(keys);
  make_keys(dir + "/foreign");
  const nlohmann::json plain = play(dir, "plain", test_domain(0), "");
  const nlohmann::json undisturbed = play(dir, "undisturbed", test_domain(1), keys);
  ASSERT_EQ(plain["status"], "finished");
  ASSERT_EQ(undisturbed["status"], "finished");
  EXPECT_EQ(undisturbed["truth_hash"], plain["truth_hash"]);
  EXPECT_EQ(undisturbed["events"], plain["events"]);

  const int domain = test_domain(2);
  const std::string result = dir + "/attacked.json";
  const pid_t match = start_binary({"legged", "match", "--half", kHalfS, "--seed", "3", "--camera", "blobs", "--domain",
                                    std::to_string(domain), "--result", result, "--quiet", "--secure", "--keys-dir",
                                    keys},
                                   dir + "/attacked.log");
  auto probe = [&](const std::string& name, const std::string& identity, const std::string& key_dir,
                   std::vector<std::string> action) {
    std::vector<std::string> argv{"security_probe", "--domain", std::to_string(domain), "--dds-profile",
                                  loopback_profile(), "--seconds", "6"};
    if (!identity.empty()) {
      for (const std::string& s : {std::string("--identity"), identity, std::string("--keys-dir"), key_dir})
        argv.push_back(s);
    }
    argv.insert(argv.end(), action.begin(), action.end());
    return Probe{name, argv};
  };
  std::vector<Probe> probes{
      probe("nocert_command", "", "", {"write-referee-command"}),
      probe("nocert_state", "", "", {"write-game-state"}),
      probe("nocert_read_blue", "", "", {"read-team", "--team", "blue"}),
      probe("foreign_command", "operator", dir + "/foreign", {"write-referee-command"}),
      probe("robot_command", "robot-red-1", keys, {"write-referee-command"}),
      probe("robot_actuator_other_partition", "robot-red-1", keys,
            {"write-actuator", "--as", "red-2", "--partition", "red-2"}),
      probe("robot_actuator_own_partition", "robot-red-1", keys,
            {"write-actuator", "--as", "red-2", "--partition", "red-1"}),
      probe("robot_read_blue", "robot-red-1", keys, {"read-team", "--team", "blue"}),
      probe("robot_read_red", "robot-red-1", keys, {"read-team", "--team", "red"}),
  };
  // Let the match begin, then attack while it plays: the probes' security
  // handshakes load the machine, and a robot whose first command of tick 0
  // came late would be marked absent (another match, not an attack's).
  const std::string world_log = (std::filesystem::path(result).parent_path() / "attacked.logs" / "worldsim.log").string();
  const auto ready_by = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read_text(world_log).find("ready on domain") == std::string::npos &&
         std::chrono::steady_clock::now() < ready_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(read_text(world_log).find("ready on domain"), std::string::npos) << read_text(world_log);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (auto& p : probes) p.pid = start_binary(p.argv, dir + "/" + p.name + ".log");
  std::map<std::string, nlohmann::json> seen;
  for (auto& p : probes) {
    EXPECT_EQ(wait_pid(p.pid, std::chrono::seconds(60)), 0) << p.name;
    seen[p.name] = probe_json(dir + "/" + p.name + ".log");
    ASSERT_FALSE(seen[p.name].is_discarded()) << p.name << ": " << read_text(dir + "/" + p.name + ".log");
  }
  ASSERT_EQ(wait_pid(match, std::chrono::seconds(300)), 0) << read_text(dir + "/attacked.log");

  // No certificate, or another CA's: nobody matches them.
  for (const char* n : {"nocert_command", "nocert_state", "nocert_read_blue", "foreign_command"}) {
    EXPECT_TRUE(seen[n]["participant"].get<bool>()) << n;
    EXPECT_EQ(seen[n]["matched"], 0) << n << ": " << seen[n];
  }
  EXPECT_EQ(seen["nocert_read_blue"]["samples"], 0);
  // A robot's identity: what its permissions do not grant is refused.
  EXPECT_FALSE(seen["robot_command"]["endpoint"].get<bool>()) << seen["robot_command"];
  EXPECT_FALSE(seen["robot_actuator_other_partition"]["endpoint"].get<bool>());
  EXPECT_FALSE(seen["robot_read_blue"]["endpoint"].get<bool>());
  EXPECT_EQ(seen["robot_read_blue"]["samples"], 0);
  // ... what they grant works (the probe could have read and written) ...
  EXPECT_TRUE(seen["robot_read_red"]["endpoint"].get<bool>());
  EXPECT_GT(seen["robot_read_red"]["samples"].get<int>(), 0) << seen["robot_read_red"];
  EXPECT_TRUE(seen["robot_actuator_own_partition"]["endpoint"].get<bool>());
  EXPECT_GE(seen["robot_actuator_own_partition"]["matched"].get<int>(), 1);
  EXPECT_GT(seen["robot_actuator_own_partition"]["written"].get<int>(), 0);
  // ... and a command naming another robot is dropped by the world.
  const nlohmann::json attacked = read_json(result);
  const std::filesystem::path logs = std::filesystem::path(result).parent_path() / "attacked.logs";
  EXPECT_NE(read_text((logs / "worldsim.log").string()).find("dropped a sample for robot 1"), std::string::npos);

  // The match is the undisturbed one; the referee never saw a probe's command.
  ASSERT_EQ(attacked["status"], "finished");
  EXPECT_EQ(attacked["truth_hash"], undisturbed["truth_hash"]);
  EXPECT_EQ(attacked["score"], undisturbed["score"]);
  EXPECT_EQ(attacked["events"], undisturbed["events"]);
  for (const auto& c : attacked["commands"]) {
    EXPECT_EQ(c.value("command_id", "").rfind("probe/", 0), std::string::npos) << c;
  }
}

}  // namespace
}  // namespace legged::itest
