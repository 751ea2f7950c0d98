// One lockstep engine (docs/architecture.md): `legged match --in-process`
// plays the match the eight processes play over DDS. For the same seed and
// configs the result's score, ticks, events and truth_hash are equal, in
// both camera modes and with team messages on and off.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

using nlohmann::json;
using std::chrono::seconds;

struct Setup {
  std::string camera;
  std::string teamcomm;
  std::string half_s;
  int seed;
};

json play(const std::string& dir, const std::string& name, const Setup& s, bool in_process, int slot) {
  const std::string result = dir + "/" + name + ".json";
  std::vector<std::string> argv = {"legged", "match", "--half", s.half_s, "--seed", std::to_string(s.seed),
                                   "--camera", s.camera, "--teamcomm", s.teamcomm, "--result", result, "--quiet"};
  if (in_process) {
    argv.push_back("--in-process");
  } else {
    argv.insert(argv.end(), {"--domain", std::to_string(test_domain(slot))});
  }
  const RunResult r = run_binary(argv, seconds(300));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return read_json(result);
}

void expect_same_match(const Setup& s, int slot) {
  const std::string dir = fresh_dir("one_engine_" + s.camera + "_" + s.teamcomm);
  const json dds = play(dir, "dds", s, false, slot);
  const json one = play(dir, "in_process", s, true, slot);
  ASSERT_FALSE(dds.is_discarded());
  ASSERT_FALSE(one.is_discarded());
  EXPECT_EQ(dds["status"], "finished");
  EXPECT_EQ(one["status"], "finished");
  EXPECT_EQ(one["engine"], "in-process");
  EXPECT_EQ(dds["score"], one["score"]);
  EXPECT_EQ(dds["ticks"], one["ticks"]);
  EXPECT_EQ(dds["playing_ticks"], one["playing_ticks"]);
  EXPECT_EQ(dds["events"], one["events"]);
  EXPECT_EQ(dds["truth_hash"], one["truth_hash"]);
  // A match worth comparing: kick-offs and state changes at least.
  EXPECT_GE(dds["events"].size(), 3u) << dds["events"].dump();
}

TEST(OneEngine, BlobCameraWithTeamMessagesIsTheDdsMatch) { expect_same_match({"blobs", "on", "60", 3}, 0); }
TEST(OneEngine, BlobCameraWithoutTeamMessagesIsTheDdsMatch) { expect_same_match({"blobs", "off", "60", 4}, 1); }
TEST(OneEngine, ImageCameraWithTeamMessagesIsTheDdsMatch) { expect_same_match({"image", "on", "20", 5}, 2); }
TEST(OneEngine, ImageCameraWithoutTeamMessagesIsTheDdsMatch) { expect_same_match({"image", "off", "20", 6}, 3); }

TEST(OneEngine, WhatOnlyProcessesHaveIsRefusedInProcess) {
  const std::string dir = fresh_dir("one_engine_refused");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--kill", "blue-2@100"}, {"--freeze", "red-1@50:500"}, {"--manual"}}) {
    std::vector<std::string> argv = {"legged", "match", "--half", "5", "--camera", "blobs", "--in-process",
                                     "--result", dir + "/r.json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    expect_bad_input(run_binary(argv, seconds(30)), "--in-process match");
  }
}

}  // namespace
}  // namespace legged::itest
