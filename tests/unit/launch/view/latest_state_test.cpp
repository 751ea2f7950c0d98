// The live view's latest state: what the DDS callbacks hand it and the
// frame it makes of the newest of each.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "launch/view/latest_state.h"

namespace legged::launch::view {
namespace {

using nlohmann::json;
namespace msg = legged::msg;

// `revision`: the GameState revision in force at the tick.
msg::WorldTruth truth(int32_t tick, double ball_x, uint32_t revision = 0) {
  msg::WorldTruth t;
  t.tick(tick);
  t.game_revision(revision);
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
  EXPECT_FALSE(s.frame_if_newer(&seen));  // what is in force at tick 10 is not known yet
  s.on_truth(truth(11, 0.2));              // no GameState was ever in force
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
  s.on_truth(truth(20, 0.2, 3));
  s.on_truth(truth(19, 0.19, 3));  // out of order: 20 is newer
  s.on_game(game(5, 3, msg::PLAY_STATE_PLAYING, 600.0));
  s.on_game(game(4, 2, msg::PLAY_STATE_SET, 600.0));  // older revision: ignored
  s.on_truth(truth(21, 0.21, 3));  // revision 3 in force at 21: tick 20's GameState is known
  s.on_truth(truth(18, 0.18, 3));  // older than the shown tick: ignored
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
  s.on_truth(truth(101, 0.0));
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
  s.on_truth(truth(120, 0.0, 3));
  s.on_truth(truth(121, 0.0, 3));
  uint64_t seen = 0;
  EXPECT_DOUBLE_EQ(json::parse(*s.frame_if_newer(&seen))["clock_s"].get<double>(), 598.0);
  s.on_game(game(130, 4, msg::PLAY_STATE_READY, 598.0));
  s.on_game(game(200, 5, msg::PLAY_STATE_PLAYING, 598.0));
  s.on_truth(truth(210, 0.0, 5));
  s.on_truth(truth(211, 0.0, 5));
  EXPECT_NEAR(json::parse(*s.frame_if_newer(&seen))["clock_s"].get<double>(), 598.0 - 10 * 0.04, 1e-9);
}

TEST(LatestState, AGameStateOrEventOfALaterTickWaitsForThatTicksTruth) {
  LatestState s;
  s.on_game(game(850, 7, msg::PLAY_STATE_PLAYING, 2.0));
  s.on_truth(truth(899, 0.0, 7));
  s.on_game(game(900, 8, msg::PLAY_STATE_FINISHED, 0.0));  // overtook the world's tick 900
  s.on_event(event(900, "finished"));
  uint64_t seen = 0;
  json j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 899);
  EXPECT_EQ(j["game"]["state"], "playing");
  EXPECT_TRUE(j["events"].empty());
  EXPECT_FALSE(s.finished());
  s.on_truth(truth(900, 0.0, 7));  // the last truth; the final GameState says nothing comes after it
  EXPECT_TRUE(s.finished());
  j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 900);
  EXPECT_EQ(j["game"]["state"], "finished");
  ASSERT_EQ(j["events"].size(), 1u);
  EXPECT_EQ(j["events"][0]["type"], "finished");
}

TEST(LatestState, WaitingSamplesAreShownWhenReleased) {
  LatestState s;
  s.on_truth(truth(1715, 0.0, 8));
  s.on_game(game(1750, 9, msg::PLAY_STATE_FINISHED, 0.0));  // truths 1716 to 1750 never come
  s.on_event(event(1750, "finished"));
  EXPECT_TRUE(s.has_waiting());
  EXPECT_FALSE(s.finished());
  s.release_waiting(LatestState::Release::kNewestTruth);
  EXPECT_TRUE(s.has_waiting());
  EXPECT_FALSE(s.finished());  // of a later tick than any truth
  s.release_waiting(LatestState::Release::kEverything);
  EXPECT_FALSE(s.has_waiting());
  EXPECT_TRUE(s.finished());
  uint64_t seen = 0;
  const json j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["game"]["state"], "finished");
  EXPECT_EQ(j["events"].size(), 1u);
}

TEST(LatestState, ATruthWaitsUntilTheGameStateInForceAtItsTickCame) {
  LatestState s;
  s.on_game(game(25, 2, msg::PLAY_STATE_READY, 600.0));
  s.on_truth(truth(49, 0.0, 2));
  s.on_truth(truth(50, 0.0, 2));
  s.on_truth(truth(51, 0.0, 3));  // revision 3 was published at tick 50, and has not come
  uint64_t seen = 0;
  json j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 49);  // tick 50 shows what was published at 50: revision 3
  EXPECT_EQ(j["game"]["state"], "ready");
  s.on_game(game(50, 3, msg::PLAY_STATE_SET, 600.0));
  j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 50);
  EXPECT_EQ(j["game"]["state"], "set");
  EXPECT_EQ(s.tick(), 51);  // the newest heard
  EXPECT_TRUE(s.has_waiting());
  s.release_waiting(LatestState::Release::kNewestTruth);  // what tick 51 waits for never came
  j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 51);
  EXPECT_EQ(j["game"]["state"], "set");
  EXPECT_FALSE(s.has_waiting());
}

TEST(LatestState, WithoutATruthYetTheGameStateIsShownAtOnce) {
  LatestState s;
  s.on_game(game(0, 1, msg::PLAY_STATE_READY, 600.0));
  uint64_t seen = 0;
  const json j = json::parse(*s.frame_if_newer(&seen));
  EXPECT_EQ(j["tick"], 0);
  EXPECT_EQ(j["game"]["state"], "ready");
}

}  // namespace
}  // namespace legged::launch::view
