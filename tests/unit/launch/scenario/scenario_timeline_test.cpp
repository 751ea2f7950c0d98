// The timeline over hand-made snapshots: when steps fire, what they send,
// and that each failure names the line, the tick, expected and seen.
#include <gtest/gtest.h>

#include "launch/scenario/scenario_parse.h"
#include "launch/scenario/scenario_timeline.h"

namespace legged::launch::scenario {
namespace {

Scenario parse(const char* text) {
  auto sc = parse_scenario(text, "t.yaml");
  EXPECT_TRUE(sc.ok()) << sc.status().message();
  return sc.ok() ? *sc : Scenario{};
}

struct Match {
  std::vector<SeenEvent> events;
  Snapshot at(int64_t tick) {
    Snapshot s;
    s.tick = tick;
    s.game = game;
    s.ball_m = ball;
    s.events = &events;
    return s;
  }
  GameState game;
  Vec2 ball;
};

TEST(ScenarioTimeline, TickTriggersFireAtTheirTickAndSendTheirActions) {
  const Scenario sc = parse("name: t\nsteps:\n  - at_tick: 10\n    do: [{ref: pause}]\n  - after_ticks: 5\n");
  Timeline t(sc);
  Match m;
  EXPECT_EQ(t.next_hold(), 10);
  EXPECT_TRUE(t.at(m.at(10)).size() == 1u);
  EXPECT_FALSE(t.finished());
  // The actions' tick counts: after_ticks 5 from tick 10, plus one tick for their effect.
  EXPECT_EQ(t.next_hold(), 16);
  EXPECT_TRUE(t.at(m.at(16)).empty());
  EXPECT_TRUE(t.passed());
}

TEST(ScenarioTimeline, AWhenStepWaitsForItsConditionAndTimesOut) {
  const Scenario sc = parse("name: t\nsteps:\n  - when: [{state: playing}]\n    timeout_s: 0.2\n");
  Timeline good(sc);
  Match m;
  EXPECT_TRUE(good.needs_every_tick());
  good.at(m.at(0));
  good.at(m.at(1));
  EXPECT_FALSE(good.finished());
  m.game.state = PlayState::kPlaying;
  good.at(m.at(2));
  EXPECT_TRUE(good.passed());

  Timeline bad(sc);
  Match idle;
  for (int64_t tick = 0; tick <= 5 && !bad.finished(); ++tick) bad.at(idle.at(tick));
  ASSERT_TRUE(bad.failure().has_value());
  EXPECT_EQ(bad.failure()->tick, 4);  // started at -1, 5 ticks allowed
  EXPECT_EQ(bad.failure()->line, 3);
  EXPECT_NE(bad.failure()->message.find("timed out after 5 ticks waiting for state playing, seen state initial"),
            std::string::npos)
      << bad.failure()->message;
}

TEST(ScenarioTimeline, AFailedExpectationSaysExpectedSeenAndTick) {
  const Scenario sc = parse("name: t\nsteps:\n  - at_tick: 3\n    expect:\n      - score: [1, 0]\n");
  Timeline t(sc);
  Match m;
  t.at(m.at(3));
  ASSERT_TRUE(t.failure().has_value());
  EXPECT_EQ(t.failure()->line, 5);
  EXPECT_EQ(t.failure()->tick, 3);
  EXPECT_EQ(t.failure()->message, "expected score 1-0, seen score 0-0");
}

TEST(ScenarioTimeline, NeverFailsAtTheEventInsideTheSpanOnly) {
  const Scenario sc = parse("name: t\nsteps:\n  - at_tick: 10\n    never: [goal]\n    for_s: 0.4\n");
  Match m;
  m.events.push_back(SeenEvent{10, "", RefereeEventType::kGoal, true, "at the start: not in the span", {}});
  m.events.push_back(SeenEvent{21, "", RefereeEventType::kGoal, true, "after the span", {}});
  Timeline quiet(sc);
  quiet.at(m.at(10));
  EXPECT_EQ(quiet.next_hold(), 20);
  quiet.at(m.at(20));
  EXPECT_TRUE(quiet.passed());

  m.events.push_back(SeenEvent{15, "", RefereeEventType::kGoal, true, "red scores", {}});
  Timeline loud(sc);
  loud.at(m.at(10));
  loud.at(m.at(20));
  ASSERT_TRUE(loud.failure().has_value());
  EXPECT_EQ(loud.failure()->tick, 15);
  EXPECT_NE(loud.failure()->message.find("red scores"), std::string::npos);
}

TEST(ScenarioTimeline, EventsCountFromTheStepStartAndAnswersByTheirId) {
  const Scenario sc = parse(
      "name: t\nsteps:\n  - at_tick: 5\n  - after_ticks: 2\n    expect:\n      - event: penalized\n"
      "      - answer: {id: x, applied: false, detail_contains: unknown robot}\n");
  Match m;
  m.events.push_back(SeenEvent{4, "", RefereeEventType::kPenalized, true, "before the step", {}});
  m.events.push_back(SeenEvent{6, "x", RefereeEventType::kRejected, false, "unknown robot: player 4", {}});
  Timeline early(sc);
  early.at(m.at(5));
  early.at(m.at(7));
  ASSERT_TRUE(early.failure().has_value());  // the penalty was before the step began
  EXPECT_NE(early.failure()->message.find("since the step began"), std::string::npos);

  m.events.push_back(SeenEvent{7, "", RefereeEventType::kPenalized, true, "in the step", {}});
  Timeline ok(sc);
  ok.at(m.at(5));
  ok.at(m.at(7));
  EXPECT_TRUE(ok.passed()) << (ok.failure() ? ok.failure()->message : "");
}

TEST(ScenarioTimeline, TruthConditionsCompareWithTheirBounds) {
  Condition c;
  c.kind = ConditionKind::kDistance;
  c.robot = RobotId{TeamColour::kRed, 1};
  c.below_m = 0.5;
  Match m;
  m.ball = {0.4, 0.0};
  Snapshot s = m.at(0);
  s.robots[0] = Pose2D{0.0, 0.0, 0.0};
  EXPECT_TRUE(evaluate(c, s, -1).ok);
  s.robots[0] = Pose2D{-0.2, 0.0, 0.0};
  const Verdict v = evaluate(c, s, -1);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.seen, "distance 0.600 m");

  Condition belief;
  belief.kind = ConditionKind::kPoseError;
  belief.robot = RobotId{TeamColour::kRed, 1};
  belief.below_m = 0.1;
  EXPECT_FALSE(evaluate(belief, s, -1).ok);  // no belief known
  s.belief = [](RobotId) { return std::optional<Pose2D>(Pose2D{-0.15, 0.05, 0.0}); };
  EXPECT_TRUE(evaluate(belief, s, -1).ok);
  s.belief = [](RobotId) { return std::optional<Pose2D>(Pose2D{0.0, 0.0, 0.0}); };
  EXPECT_FALSE(evaluate(belief, s, -1).ok);
}

TEST(ScenarioTimeline, TheClockConditionReadsTheGameState) {
  const Scenario sc = parse("name: t\nsteps:\n  - expect: [{clock_s: {above: 10, below: 20}}]\n");
  Match m;
  m.game.half_remaining_s = 15.0;
  Timeline inside(sc);
  inside.at(m.at(0));
  EXPECT_TRUE(inside.passed());
  m.game.half_remaining_s = 20.0;
  Timeline outside(sc);
  outside.at(m.at(0));
  ASSERT_TRUE(outside.failure().has_value());
  EXPECT_EQ(outside.failure()->message, "expected clock below 20.000 s and above 10.000 s, seen clock 20.000 s");
}

}  // namespace
}  // namespace legged::launch::scenario
