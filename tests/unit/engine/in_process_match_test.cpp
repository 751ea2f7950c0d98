// The lockstep engine in one process (engine/in_process_match.h): a match
// is a pure function of its definition, every tick reaches the observer
// once with the whole view, and the record it writes is the summary's.
#include "engine/in_process_match.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "common/config/config_paths.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::engine {
namespace {

MatchDef short_match(uint64_t seed, worldsim::CameraMode camera = worldsim::CameraMode::kBlobs) {
  const std::string dir = config_dir();
  MatchDef d;
  d.field = *FieldModel::load(dir + "/field.yaml");
  d.robot = *RobotModel::load(dir + "/robot.yaml");
  d.robot_distance = robot::testing::committed_robot_distance();
  d.rules = *referee::RulesDef::load(dir + "/rules/robocup2000.yaml");
  d.rules.half_s = 10.0;
  d.teams = {*TeamConfig::load(*team_config_path(dir, "unsw")), *TeamConfig::load(*team_config_path(dir, "cmu"))};
  d.seed = seed;
  d.camera = camera;
  return d;
}

TEST(InProcessMatch, TheSameDefinitionGivesTheSameMatch) {
  auto a = InProcessMatch(short_match(4)).run();
  auto b = InProcessMatch(short_match(4)).run();
  ASSERT_TRUE(a.ok()) << a.status().message();
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_TRUE(a->finished);
  EXPECT_EQ(a->ticks, b->ticks);
  EXPECT_EQ(a->score, b->score);
  EXPECT_EQ(a->truth_hash, b->truth_hash);
  // Another seed is another match.
  auto c = InProcessMatch(short_match(5)).run();
  ASSERT_TRUE(c.ok());
  EXPECT_NE(a->truth_hash, c->truth_hash);
}

TEST(InProcessMatch, EveryTickReachesTheObserverOnceWithTheWholeView) {
  std::set<int64_t> ticks;
  int64_t last = -1;
  bool in_order = true;
  bool whole = true;
  auto s = InProcessMatch(short_match(4)).run([&](const TickView& v) {
    in_order = in_order && v.tick == last + 1;
    last = v.tick;
    ticks.insert(v.tick);
    whole = whole && v.world && v.step && v.referee && v.world->tick() == v.tick;
    for (int w = 0; w < kMaxRobots; ++w) whole = whole && v.inputs[w] && v.outputs[w] && v.brains[w];
    whole = whole && v.inputs[0]->tick == v.tick;
  });
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(in_order);
  EXPECT_TRUE(whole);
  EXPECT_EQ(static_cast<int64_t>(ticks.size()), s->ticks);
  // Two halves of 250 clock ticks, plus READY and SET.
  EXPECT_GT(s->ticks, 500);
}

TEST(InProcessMatch, TheResultFileIsTheRefereesRecordOfTheSummary) {
  const std::string path = (std::filesystem::temp_directory_path() / "legged_engine_test_result.json").string();
  std::filesystem::remove(path);
  MatchDef d = short_match(6);
  d.result_path = path;
  auto s = InProcessMatch(d).run();
  ASSERT_TRUE(s.ok());
  std::ifstream in(path);
  const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(r.is_discarded());
  EXPECT_EQ(r["status"], "finished");
  EXPECT_EQ(r["ticks"].get<int64_t>(), s->ticks);
  EXPECT_EQ(r["score"][0].get<int>(), s->score[0]);
  EXPECT_EQ(r["score"][1].get<int>(), s->score[1]);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(s->truth_hash));
  EXPECT_EQ(r["truth_hash"], hex);
}

TEST(InProcessMatch, AnUnwritableResultIsAnError) {
  MatchDef d = short_match(4);
  d.log_path = "/proc/no/such/dir/log.jsonl";
  auto s = InProcessMatch(d).run();
  EXPECT_FALSE(s.ok());
}

}  // namespace
}  // namespace legged::engine
