// The record bodies of wire samples (common/matchlog/wire_bodies.h): the
// shapes of log_record.h, and numbers as the log writes them.
#include "common/matchlog/wire_bodies.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged::matchlog {
namespace {

TEST(WireBodies, AFloatWidenedToDoubleIsWrittenAsItsShortestDecimal) {
  EXPECT_EQ(log_number(static_cast<double>(-1.3f)), -1.3);
  EXPECT_EQ(static_cast<float>(log_number(static_cast<double>(0.1f))), 0.1f);
  EXPECT_EQ(log_number(0.1), 0.1);                  // not a float: exact
  EXPECT_EQ(log_number(1.0 / 3.0), 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(log_number(std::nan(""))));
}

TEST(WireBodies, TruthAndStatusHaveTheLogsShapes) {
  legged::msg::WorldTruth t;
  t.tick(7);
  t.ball_x_m(static_cast<double>(0.25f));
  t.state_hash(0xabcULL);
  legged::msg::RobotTruth r;
  r.robot_id(4);
  r.pose().x_m(static_cast<double>(-1.3f));
  r.active(true);
  t.robots().push_back(r);
  const nlohmann::json truth = truth_body(t);
  EXPECT_EQ(truth["tick"], 7);
  EXPECT_EQ(truth["ball"][0], 0.25);
  EXPECT_EQ(truth["state_hash"], "0000000000000abc");
  EXPECT_EQ(truth["robots"][0]["id"], 4);
  EXPECT_EQ(truth["robots"][0]["x_m"], -1.3);
  EXPECT_EQ(truth["robots"][0]["active"], true);

  legged::msg::RobotStatus s;
  s.robot_id(2);
  s.tick(9);
  s.belief_pose().y_m(static_cast<double>(0.7f));
  s.pose_confidence(640.0f);
  s.skill("push");
  const nlohmann::json status = robot_status_body(s);
  EXPECT_EQ(status["id"], 2);
  EXPECT_EQ(status["tick"], 9);
  EXPECT_EQ(status["belief"]["y_m"], 0.7);
  EXPECT_EQ(status["belief"]["confidence"], 640.0);
  EXPECT_EQ(status["skill"], "push");
}

TEST(WireBodies, TheGameObjectNamesStatesAndColours) {
  GameState g;
  g.state = PlayState::kPlaying;
  g.kickoff_team = TeamColour::kBlue;
  g.teams[0].score = 2;
  const nlohmann::json game = game_object(g);
  EXPECT_EQ(game["state"], play_state_name(PlayState::kPlaying));
  EXPECT_EQ(game["kickoff_team"], "blue");
  EXPECT_EQ(game["teams"][0]["score"], 2);
  EXPECT_EQ(game["teams"].size(), 2u);
}

}  // namespace
}  // namespace legged::matchlog
