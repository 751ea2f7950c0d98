// A short match over DDS with the real processes: it finishes with the
// expected tick count, every robot answered every tick, and the ball moved.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

constexpr int kHalfS = 30;
constexpr int kTicksPerHalf = kHalfS * 25;

TEST(ShortMatch, FinishesWithTheExpectedTicksEveryRobotAnsweringAndTheBallMoving) {
  const std::string dir = fresh_dir("short_match");
  const RunResult r = run_binary({"legged", "match", "--half", std::to_string(kHalfS), "--seed", "11", "--domain",
                                  std::to_string(test_domain(0)), "--result", dir + "/result.json", "--log",
                                  dir + "/match.jsonl", "--quiet"},
                                 std::chrono::seconds(240));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("final: UNSW United"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("result: " + dir + "/result.json"), std::string::npos) << r.out;

  const nlohmann::json res = read_json(dir + "/result.json");
  ASSERT_FALSE(res.is_discarded());
  EXPECT_EQ(res["status"], "finished");
  EXPECT_EQ(res["home"], "unsw");
  EXPECT_EQ(res["away"], "cmu");
  EXPECT_EQ(res["seed"], 11);
  EXPECT_EQ(res["half_s"], kHalfS);
  // Exactly two halves of play, 25 ticks per simulated second.
  EXPECT_EQ(res["playing_ticks"], 2 * kTicksPerHalf);
  EXPECT_GT(res["ticks"].get<int>(), 2 * kTicksPerHalf);
  EXPECT_NEAR(res["sim_s"].get<double>(), res["ticks"].get<int>() * 0.04, 1e-9);
  // Every robot answered every tick in time.
  ASSERT_EQ(res["missed_answers"].size(), 6u);
  for (const auto& m : res["missed_answers"]) EXPECT_EQ(m, 0);
  // Eight processes, all ended cleanly.
  ASSERT_EQ(res["processes"].size(), 8u);
  for (const auto& p : res["processes"]) EXPECT_EQ(p["exit_code"], 0) << p["name"];
  const int goals = res["score"][0].get<int>() + res["score"][1].get<int>();
  int goal_events = 0, kickoffs = 0;
  for (const auto& e : res["events"]) {
    goal_events += e["type"] == "goal";
    kickoffs += e["type"] == "kickoff";
  }
  EXPECT_EQ(goal_events, goals);
  EXPECT_EQ(kickoffs, 2 + goals);  // each half, and after each goal
  EXPECT_EQ(res["truth_hash"].get<std::string>().size(), 16u);
  // The world never reported a robot missing, not even at the final
  // whistle, when the robots stop: it ends as soon as the referee's END is
  // in instead of waiting out --tick-timeout-ms for commands.
  std::ifstream world_log(dir + "/result.logs/worldsim.log");
  ASSERT_TRUE(world_log) << "no world log in " << dir << "/result.logs";
  std::stringstream world_text;
  world_text << world_log.rdbuf();
  EXPECT_EQ(world_text.str().find("no command from"), std::string::npos) << world_text.str();
  EXPECT_NE(world_text.str().find("match ended by the referee"), std::string::npos) << world_text.str();

  // The log has one truth per tick, and the ball left the centre spot.
  int truths = 0;
  double max_ball_r = 0;
  bool saw_playing = false;
  for (const auto& line : read_json_lines(dir + "/match.jsonl")) {
    ASSERT_FALSE(line.is_discarded());
    if (line["kind"] == "truth") {
      EXPECT_EQ(line["tick"], truths);
      ++truths;
      max_ball_r = std::max(max_ball_r, std::hypot(line["ball"][0].get<double>(), line["ball"][1].get<double>()));
    } else if (line["kind"] == "game_state") {
      saw_playing = saw_playing || line["game"]["state"] == "playing";
    }
  }
  EXPECT_EQ(truths, res["ticks"].get<int>());
  EXPECT_TRUE(saw_playing);
  EXPECT_GT(max_ball_r, 0.3) << "the ball never moved far from the centre spot";
}

}  // namespace
}  // namespace legged::itest
