// The frame the page draws, from a match log indexed for the replay: the
// truth, game state, clock, statuses and events of the tick asked for.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launch/view/frame_shape.h"
#include "launch/view/replay_index.h"

namespace legged::launch::view {
namespace {

using matchlog::LogRecord;
using matchlog::RecordKind;
using nlohmann::json;

LogRecord truth(int64_t tick, double ball_x) {
  return {RecordKind::kTruth, tick, json{{"tick", tick}, {"ball", {ball_x, 0.0}}, {"robots", json::array()}}};
}

LogRecord game(int64_t tick, const char* state, double remaining_s, int red_score) {
  json teams = json::array({json{{"name", "unsw"}, {"score", red_score}}, json{{"name", "cmu"}, {"score", 0}}});
  return {RecordKind::kGameState, tick,
          json{{"game", {{"tick", tick}, {"state", state}, {"half", 1}, {"half_remaining_s", remaining_s},
                         {"paused", false}, {"teams", teams}}}}};
}

LogRecord event(int64_t tick, const char* type) {
  return {RecordKind::kEvent, tick, json{{"tick", tick}, {"type", type}, {"detail", ""}, {"robots", json::array()}}};
}

LogRecord status(int64_t tick, int id, double x) {
  return {RecordKind::kRobotStatus, tick, json{{"tick", tick}, {"id", id}, {"belief", {{"x_m", x}}}}};
}

// A 300-tick log: ready at 0, playing from 50 with 600 s, a goal at 200
// (celebration: the referee still says playing), ready at 250.
std::vector<LogRecord> a_log() {
  std::vector<LogRecord> r;
  r.push_back({RecordKind::kMeta, 0, json{{"home", "unsw"}}});
  for (int64_t t = 0; t < 300; ++t) {
    r.push_back(truth(t, 0.001 * static_cast<double>(t)));
    if (t == 0) r.push_back(game(0, "ready", 600.0, 0));
    if (t == 50) r.push_back(game(50, "playing", 600.0, 0));
    if (t == 200) {
      r.push_back(event(200, "goal"));
      r.push_back(game(200, "playing", 594.0, 1));
    }
    if (t == 250) r.push_back(game(250, "ready", 594.0, 1));
    if (t % 2 == 0) r.push_back(status(t, 4, 0.01 * static_cast<double>(t)));
  }
  return r;
}

TEST(ReplayFrame, FrameAtATickHasThatTicksTruthGameAndStatus) {
  auto index = ReplayIndex::build(a_log());
  ASSERT_TRUE(index.ok()) << index.status().message();
  EXPECT_EQ(index->first_tick(), 0);
  EXPECT_EQ(index->last_tick(), 299);
  const json f = json::parse(index->frame_at(151));
  EXPECT_EQ(f["kind"], "frame");
  EXPECT_EQ(f["mode"], "replay");
  EXPECT_EQ(f["tick"], 151);
  EXPECT_EQ(f["truth"]["tick"], 151);
  EXPECT_DOUBLE_EQ(f["truth"]["ball"][0].get<double>(), 0.151);
  EXPECT_EQ(f["game"]["state"], "playing");
  EXPECT_EQ(f["statuses"].size(), 6u);
  EXPECT_TRUE(f["statuses"][0].is_null());
  EXPECT_EQ(f["statuses"][4]["tick"], 150);  // the newest at or before 151
}

TEST(ReplayFrame, TheClockRunsInPlayAndStandsWhileAGoalIsCelebrated) {
  auto index = ReplayIndex::build(a_log());
  ASSERT_TRUE(index.ok());
  auto clock = [&](int64_t t) { return json::parse(index->frame_at(t))["clock_s"].get<double>(); };
  EXPECT_DOUBLE_EQ(clock(10), 600.0);                 // ready: stands
  EXPECT_DOUBLE_EQ(clock(50), 600.0);
  EXPECT_NEAR(clock(150), 600.0 - 100 * 0.04, 1e-9);  // playing: 100 ticks later
  EXPECT_DOUBLE_EQ(clock(220), 594.0);                // after the goal: stands
  EXPECT_DOUBLE_EQ(clock(260), 594.0);
}

TEST(ReplayFrame, EventsUpToTheTickAndTheScoreAfterTheGoal) {
  auto index = ReplayIndex::build(a_log());
  ASSERT_TRUE(index.ok());
  EXPECT_TRUE(json::parse(index->frame_at(199))["events"].empty());
  const json f = json::parse(index->frame_at(200));
  ASSERT_EQ(f["events"].size(), 1u);
  EXPECT_EQ(f["events"][0]["type"], "goal");
  EXPECT_EQ(f["game"]["teams"][0]["score"], 1);
  const json& timeline = index->timeline();
  EXPECT_EQ(timeline["first_tick"], 0);
  EXPECT_EQ(timeline["last_tick"], 299);
  ASSERT_EQ(timeline["events"].size(), 1u);
  EXPECT_EQ(timeline["events"][0]["tick"], 200);
}

TEST(ReplayFrame, TicksOutsideTheLogAreClampedAndALogWithoutTruthIsAnError) {
  auto index = ReplayIndex::build(a_log());
  ASSERT_TRUE(index.ok());
  EXPECT_EQ(json::parse(index->frame_at(-50))["tick"], 0);
  EXPECT_EQ(json::parse(index->frame_at(100000))["tick"], 299);
  EXPECT_FALSE(ReplayIndex::build({game(0, "ready", 600.0, 0)}).ok());
}

TEST(FrameShape, NullPartsAreNullAndTheClockOfNoGameIsZero) {
  FrameParts p;
  p.tick = 7;
  const json f = json::parse(frame_text(FrameMode::kLive, p));
  EXPECT_EQ(f["mode"], "live");
  EXPECT_TRUE(f["truth"].is_null());
  EXPECT_TRUE(f["game"].is_null());
  EXPECT_EQ(f["statuses"].size(), 6u);
  EXPECT_DOUBLE_EQ(clock_at(nullptr, 7, ClockContext{}), 0.0);
}

}  // namespace
}  // namespace legged::launch::view
