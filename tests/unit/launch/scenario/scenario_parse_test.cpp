// The scenario file format: what it reads, and that every mistake is
// refused as FILE:LINE: what.
#include <gtest/gtest.h>

#include "launch/scenario/scenario_parse.h"

namespace legged::launch::scenario {
namespace {

const char* kGood = R"(name: example
description: all the parts
match: {home: unsw, away: cmu, half_s: 30, seed: 9, camera: image, legs: off, teamcomm: off, restart: never}
place:
  - place_ball: [0.5, -0.25]
  - place_robot: {robot: blue-2, x_m: 0.1, y_m: 0.2, heading_rad: 3.0}
steps:
  - name: first
    at_s: 2
    expect: [{state: playing}, {score: [1, 2]}]
    do:
      - ref: penalize red 3
        reason: pushing
        id: p1
      - kill: referee
      - stop: worldsim
        ms: 250
  - on_event: {type: penalized, robot: red-3, detail_contains: push}
    timeout_s: 4
  - when: [{distance: {from: red-1, to: ball, below_m: 0.3}}, {ball_in: {x_m: [-1, 0]}}]
  - after_ticks: 3
    never: [goal]
    for_s: 1
end: whistle
wall_timeout_s: 50
)";

TEST(ScenarioParse, ReadsEveryPart) {
  auto sc = parse_scenario(kGood, "good.yaml");
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  EXPECT_EQ(sc->name, "example");
  EXPECT_EQ(sc->match.seed, 9u);
  EXPECT_EQ(sc->match.camera, "image");
  EXPECT_EQ(sc->match.restart, "never");
  ASSERT_EQ(sc->place.size(), 2u);
  EXPECT_EQ(sc->place[0].args, (std::vector<std::string>{"ball", "0.5", "-0.25"}));
  EXPECT_EQ(sc->place[1].args, (std::vector<std::string>{"blue", "2", "0.1", "0.2", "3.0"}));
  ASSERT_EQ(sc->steps.size(), 4u);
  const Step& s0 = sc->steps[0];
  EXPECT_EQ(s0.trigger, TriggerKind::kAtTick);
  EXPECT_EQ(s0.ticks, 50);
  ASSERT_EQ(s0.expect.size(), 2u);
  EXPECT_EQ(s0.expect[1].score[1], 2);
  ASSERT_EQ(s0.actions.size(), 3u);
  EXPECT_EQ(s0.actions[0].verb, "penalize");
  EXPECT_EQ(s0.actions[0].args, (std::vector<std::string>{"red", "3"}));
  EXPECT_EQ(s0.actions[0].reason, "pushing");
  EXPECT_EQ(s0.actions[0].id, "p1");
  EXPECT_EQ(s0.actions[1].kind, ActionKind::kKill);
  EXPECT_EQ(s0.actions[2].kind, ActionKind::kStop);
  EXPECT_EQ(s0.actions[2].stop_ms, 250);
  EXPECT_EQ(sc->steps[1].trigger, TriggerKind::kWhen);
  EXPECT_EQ(sc->steps[1].timeout_ticks, 100);
  EXPECT_EQ(sc->steps[1].when[0].event.robot->name(), "red-3");
  EXPECT_EQ(sc->steps[2].when.size(), 2u);
  EXPECT_FALSE(sc->steps[2].when[0].other.has_value());  // the ball
  EXPECT_EQ(sc->steps[3].span_ticks, 25);
  EXPECT_EQ(sc->end, EndKind::kWhistle);
  EXPECT_DOUBLE_EQ(sc->wall_timeout_s, 50.0);
}

struct Bad {
  const char* text;
  const char* want;  // the start of the message after "bad.yaml:"
};

TEST(ScenarioParse, DefaultCommandIdsAreShortAndDistinct) {
  const std::string long_name = "/a/very/long/directory/name/that/goes/on/and/on/" + std::string(80, 'x') + ".yaml";
  auto sc = parse_scenario("name: x\nsteps:\n  - do: [{ref: pause}, {ref: resume}]\n", long_name);
  ASSERT_TRUE(sc.ok()) << sc.status().message();
  const auto& a = sc->steps[0].actions;
  ASSERT_EQ(a.size(), 2u);
  EXPECT_LE(a[0].id.size(), 64u);
  EXPECT_LE(a[1].id.size(), 64u);
  EXPECT_NE(a[0].id, a[1].id);
}

TEST(ScenarioParse, MistakesNameTheLine) {
  const Bad cases[] = {
      {"name: x\n", "1: steps is required"},
      {"name: x\nsteps:\n  - at_tick: 1\n    colour: red\n", "4: steps[0].colour: unknown key"},
      {"name: x\nsteps:\n  - expect:\n      - scroe: [1, 0]\n", "4: steps[0].expect.scroe: unknown condition"},
      {"name: x\nsteps:\n  - expect: [{state: kicking}]\n", "3: steps[0].expect.state: kicking is not one of"},
      {"name: x\nsteps:\n  - do:\n      - kill: red-4\n", "4: steps[0].do.kill: red-4 is not a match process"},
      {"name: x\nsteps:\n  - at_tick: 1\n    after_s: 2\n", "3: steps[0]: at most one trigger"},
      {"name: x\nsteps:\n  - at_tick: 1\n    timeout_s: 2\n", "4: steps[0].timeout_s: only with when or on_event"},
      {"name: x\nsteps:\n  - expect: [{penalized: green-1}]\n", "3: steps[0].expect.penalized: green-1 is not a robot"},
      {"name: x\nmatch: {in_process: true}\nsteps:\n  - do:\n      - kill: red-2\n",
       "5: kill, restart and stop need processes; match.in_process runs none"},
      {"name: x\nsteps:\n  - never: [goal]\n", "3: steps[0]: never and for_s go together"},
      {"name: x\nsteps:\n  - on_event: goals\n", "3: steps[0].on_event: goals is not a referee event type"},
      {"name: x\nsteps:\n  - on_event: {type: Goal}\n", "3: steps[0].on_event.type: Goal is not a referee event type"},
      {"name: x\nsteps: [\n", "3:"},
      {"name: x\nsteps:\n  - do: [{stop: worldsim}]\n", "3: steps[0].do: stop needs ms"},
      {"name: x\nsteps:\n  - do:\n      - ref: pause\n        id: 0123456789012345678901234567890123456789012345678901234567890123456789\n",
       "4: steps[0].do.id: 1 to 64 characters"},
  };
  for (const Bad& b : cases) {
    auto sc = parse_scenario(b.text, "bad.yaml");
    ASSERT_FALSE(sc.ok()) << b.text;
    EXPECT_EQ(sc.status().message().rfind(std::string("bad.yaml:") + b.want, 0), 0u)
        << "got: " << sc.status().message() << "\nwant: bad.yaml:" << b.want;
  }
}

}  // namespace
}  // namespace legged::launch::scenario
