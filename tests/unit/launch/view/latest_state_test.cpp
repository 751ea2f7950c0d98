// The live view's latest state: what the DDS callbacks hand it and the
// frame it makes of the newest of each.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launch/view/latest_state.h"

namespace legged::launch::view {
namespace {

using nlohmann::json;
namespace msg = legged::msg;

msg::WorldTruth truth(int32_t tick, double ball_x) {
  msg::WorldTruth t;
  t.tick(tick);
  t.ball_x_m(ball_x);
  msg::RobotTruth r;
  r.robot_id(2);
  r.pose().x_m(0.5);
  r.active(true);
  t.robots().push_back(r);
  return t;
}

msg::GameState game(int32_t tick, uint32_t revision, msg::PlayState state, double remaining_s) {
  msg::GameState g;
  g.tick(tick);
  g.revision(revision);
  g.state(state);
  g.half(1);
  g.half_remaining_s(remaining_s);
  g.teams()[0].name("unsw");
  g.teams()[1].name("cmu");
  g.teams()[1].colour(1);
  return g;
}

msg::RefereeEvent event(int32_t tick, const char* type) {
  msg::RefereeEvent e;
  e.tick(tick);
  e.type(type);
  e.detail("d");
  return e;
}

TEST(LatestState, NoFrameUntilSomethingCameAndThenOnlyWhenSomethingChanged) {
  LatestState s;
  uint64_t seen = 0;
  EXPECT_FALSE(s.frame_if_newer(&seen));
  s.on_truth(truth(10, 0.1));
  auto f = s.frame_if_newer(&seen);
  ASSERT_TRUE(f);
  EXPECT_FALSE(s.frame_if_newer(&seen));  // nothing new
  const json j = json::parse(*f);
  EXPECT_EQ(j["mode"], "live");
  EXPECT_EQ(j["tick"], 10);
  EXPECT_EQ(j["truth"]["robots"][0]["id"], 2);
  EXPECT_TRUE(j["game"].is_null());
}

TEST(LatestState, KeepsTheNewestTruthGameAndStatus) {
  LatestState s;
  s.on_truth(truth(20, 0.2));
  s.on_truth(truth(19, 0.19));  // late: ignored
  s.on_game(game(5, 3, msg::PLAY_STATE_PLAYING, 600.0));
  s.on_game(game(4, 2, msg::PLAY_STATE_SET, 600.0));  // older revision: ignored
  msg::RobotStatus st;
  st.robot_id(4);
  st.tick(18);
  st.belief_pose().x_m(1.25);
  s.on_status(st);
  st.tick(17);
  st.belief_pose().x_m(9.0);
  s.on_status(st);  // older: ignored
  uint64_t seen = 0;
  const json j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 20);
  EXPECT_DOUBLE_EQ(j["truth"]["ball"][0].get<double>(), 0.2);
  EXPECT_EQ(j["game"]["state"], "playing");
  EXPECT_EQ(j["game"]["teams"][0]["name"], "unsw");
  EXPECT_NEAR(j["clock_s"].get<double>(), 600.0 - 15 * 0.04, 1e-9);  // 15 ticks of play since the GameState
  EXPECT_DOUBLE_EQ(j["statuses"][4]["belief"]["x_m"].get<double>(), 1.25);
  EXPECT_TRUE(j["statuses"][0].is_null());
}

TEST(LatestState, EventsOnceEachTheLastTwelveAndNoHeldMarkers) {
  LatestState s;
  s.on_truth(truth(100, 0.0));
  s.on_event(event(1, "kickoff"));
  s.on_event(event(1, "kickoff"));  // a resumed referee's repeat
  s.on_event(event(2, "held"));
  for (int i = 0; i < 20; ++i) s.on_event(event(10 + i, "penalized"));
  uint64_t seen = 0;
  const json j = json::parse(*s.frame_if_newer(&seen));
  ASSERT_EQ(j["events"].size(), kFrameEvents);
  EXPECT_EQ(j["events"].back()["tick"], 29);
  for (const auto& e : j["events"]) EXPECT_NE(e["type"], "held");
}

TEST(LatestState, TheClockStandsAfterAGoalUntilTheNextKickOff) {
  LatestState s;
  s.on_game(game(0, 1, msg::PLAY_STATE_READY, 600.0));
  s.on_game(game(50, 2, msg::PLAY_STATE_PLAYING, 600.0));
  s.on_event(event(100, "goal"));
  s.on_game(game(100, 3, msg::PLAY_STATE_PLAYING, 598.0));
  s.on_truth(truth(120, 0.0));
  uint64_t seen = 0;
  EXPECT_DOUBLE_EQ(json::parse(*s.frame_if_newer(&seen))["clock_s"].get<double>(), 598.0);
  s.on_game(game(130, 4, msg::PLAY_STATE_READY, 598.0));
  s.on_game(game(200, 5, msg::PLAY_STATE_PLAYING, 598.0));
  s.on_truth(truth(210, 0.0));
  EXPECT_NEAR(json::parse(*s.frame_if_newer(&seen))["clock_s"].get<double>(), 598.0 - 10 * 0.04, 1e-9);
}

}  // namespace
}  // namespace legged::launch::view
