// The match log over DDS: `legged match --log FILE.mcap` changes nothing in
// the match (the same truth_hash as without a log), and the log holds what
// a viewer shows: the meta record first, one truth per tick, the robots'
// beliefs (RobotStatus) at least 5 times a simulated second each, in tick
// order. A bad log extension is refused before anything starts.
#include <gtest/gtest.h>

#include <array>

#include "common/matchlog/log_reader.h"
#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

constexpr int kHalfS = 10;

std::string play(const std::string& dir, const std::string& name, int slot, const std::string& log) {
  std::vector<std::string> argv{"legged", "match", "--half", std::to_string(kHalfS), "--seed", "5", "--camera",
                                "blobs", "--domain", std::to_string(test_domain(slot)), "--result",
                                dir + "/" + name + ".json", "--quiet"};
  if (!log.empty()) argv.insert(argv.end(), {"--log", log});
  const RunResult r = run_binary(argv, std::chrono::seconds(240));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return read_json(dir + "/" + name + ".json").value("truth_hash", std::string());
}

TEST(MatchLog, AnMcapLogChangesNothingAndHoldsTruthStatesAndBeliefs) {
  const std::string dir = fresh_dir("match_log");
  const std::string plain = play(dir, "plain", 0, "");
  const std::string logged = play(dir, "logged", 1, dir + "/match.mcap");
  ASSERT_EQ(plain.size(), 16u);
  EXPECT_EQ(logged, plain) << "the log changed the match";

  auto log = matchlog::read_log(dir + "/match.mcap");
  ASSERT_TRUE(log.ok()) << log.status().message();
  ASSERT_FALSE(log->empty());
  EXPECT_EQ(log->front().kind, matchlog::RecordKind::kMeta);
  EXPECT_EQ(log->front().body["seed"], 5);
  int64_t truths = 0, last_tick = 0;
  bool saw_state = false;
  std::array<int, 6> beliefs{};
  for (const matchlog::LogRecord& r : *log) {
    EXPECT_GE(r.tick, last_tick);
    last_tick = r.tick;
    if (r.kind == matchlog::RecordKind::kTruth) {
      EXPECT_EQ(r.body["tick"], truths);
      ++truths;
    }
    saw_state = saw_state || r.kind == matchlog::RecordKind::kGameState;
    if (r.kind == matchlog::RecordKind::kRobotStatus) {
      const int id = r.body["id"].get<int>();
      ASSERT_TRUE(id >= 0 && id < 6);
      ++beliefs[id];
      EXPECT_LE(r.body["tick"].get<int64_t>(), r.tick) << "a belief logged before its cycle";
    }
  }
  const nlohmann::json result = read_json(dir + "/logged.json");
  EXPECT_EQ(truths, result["ticks"].get<int64_t>());
  EXPECT_TRUE(saw_state);
  const double sim_s = static_cast<double>(truths) * 0.04;
  for (int id = 0; id < 6; ++id) EXPECT_GE(beliefs[id], 5.0 * sim_s) << "robot " << id;
}

TEST(MatchLog, AnUnknownLogExtensionIsRefusedBeforeTheMatch) {
  const std::string dir = fresh_dir("match_log_bad");
  for (const bool in_process : {false, true}) {
    std::vector<std::string> argv{"legged", "match", "--half", "5", "--domain", std::to_string(test_domain(2)),
                                  "--result", dir + "/r.json", "--log", dir + "/match.txt", "--quiet"};
    if (in_process) argv.push_back("--in-process");
    const RunResult r = run_binary(argv, std::chrono::seconds(60));
    expect_bad_input(r, "--log: " + dir + "/match.txt: unknown log format (use .mcap or .jsonl)");
  }
}

}  // namespace
}  // namespace legged::itest
