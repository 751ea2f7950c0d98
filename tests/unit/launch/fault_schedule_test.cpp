#include "launch/fault_schedule.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace legged::launch {
namespace {

TEST(FaultSchedule, ParsesAKill) {
  auto f = parse_kill("blue-2@1500");
  ASSERT_TRUE(f.ok()) << f.status().message();
  EXPECT_EQ(f->kind, FaultKind::kKill);
  EXPECT_EQ(f->process, "blue-2");
  EXPECT_EQ(f->tick, 1500);
  EXPECT_EQ(f->origin, "--kill");
  EXPECT_TRUE(parse_kill("worldsim@0").ok());
  EXPECT_TRUE(parse_kill("referee@100000000").ok());
}

TEST(FaultSchedule, ParsesAFreeze) {
  auto f = parse_freeze("red-1@500:3000");
  ASSERT_TRUE(f.ok()) << f.status().message();
  EXPECT_EQ(f->kind, FaultKind::kFreeze);
  EXPECT_EQ(f->process, "red-1");
  EXPECT_EQ(f->tick, 500);
  EXPECT_EQ(f->freeze_ms, 3000);
}

void expect_error(const Status& s, const std::string& starts, const std::string& contains) {
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind(starts, 0), 0u) << s.message();
  EXPECT_NE(s.message().find(contains), std::string::npos) << s.message();
}

TEST(FaultSchedule, RefusesBadKillsNamingTheFlag) {
  expect_error(parse_kill("blue-2").status(), "--kill: blue-2: ", "NAME@TICK");
  expect_error(parse_kill("blue-4@10").status(), "--kill: blue-4@10: ", "unknown process 'blue-4'");
  expect_error(parse_kill("legged@10").status(), "--kill: ", "unknown process");
  expect_error(parse_kill("@10").status(), "--kill: ", "unknown process ''");
  for (const char* tick : {"", "x", "-1", "+5", " 5", "5 ", "1.5", "100000001", "99999999999999999999"}) {
    expect_error(parse_kill(std::string("red-1@") + tick).status(), "--kill: ", "TICK");
  }
}

TEST(FaultSchedule, RefusesBadFreezes) {
  expect_error(parse_freeze("red-1@10").status(), "--freeze: ", "NAME@TICK:MS");
  expect_error(parse_freeze("red-1@x:10").status(), "--freeze: ", "TICK 'x'");
  expect_error(parse_freeze("red-1@10:0").status(), "--freeze: ", "MS '0'");
  expect_error(parse_freeze("red-1@10:600001").status(), "--freeze: ", "MS");
  expect_error(parse_freeze("red-1@10:").status(), "--freeze: ", "MS ''");
  expect_error(parse_freeze("red-9@10:5").status(), "--freeze: ", "unknown process");
}

TEST(FaultSchedule, ParsesChaos) {
  auto c = parse_chaos("7");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->seed, 7u);
  EXPECT_EQ(c->kills, 1);
  c = parse_chaos("7:5");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->kills, 5);
  expect_error(parse_chaos("").status(), "--chaos: ", "SEED");
  expect_error(parse_chaos(":3").status(), "--chaos: ", "SEED");
  expect_error(parse_chaos("x").status(), "--chaos: ", "SEED");
  expect_error(parse_chaos("7:0").status(), "--chaos: ", "N '0'");
  expect_error(parse_chaos("7:65").status(), "--chaos: ", "N '65'");
  expect_error(parse_chaos("7:2:3").status(), "--chaos: ", "N '2:3'");
}

TEST(FaultSchedule, TheSpanIsTwoHalvesAtTwentyFiveTicksASecond) {
  EXPECT_EQ(match_span_ticks(600), 30000);
  EXPECT_EQ(match_span_ticks(30), 1500);
  EXPECT_EQ(match_span_ticks(0.001), 1);
}

TEST(FaultSchedule, ChaosIsSeededSortedAndInsideTheSpan) {
  const ChaosSpec spec{42, 20};
  const auto a = draw_chaos(spec, 1500);
  const auto b = draw_chaos(spec, 1500);
  ASSERT_EQ(a.size(), 20u);
  EXPECT_EQ(a, b) << "the same seed must give the same schedule";
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].kind, FaultKind::kKill);
    EXPECT_EQ(a[i].origin, "--chaos");
    EXPECT_TRUE(is_match_process(a[i].process)) << a[i].process;
    EXPECT_GE(a[i].tick, 1500 / 20);
    EXPECT_LE(a[i].tick, 1500 * 19 / 20);
    if (i > 0) {
      EXPECT_LE(a[i - 1].tick, a[i].tick);
    }
  }
  EXPECT_NE(draw_chaos({43, 20}, 1500), a) << "another seed, another schedule";
  // A tiny span still gives legal ticks.
  for (const Fault& f : draw_chaos({1, 5}, 3)) {
    EXPECT_GE(f.tick, 1);
    EXPECT_LE(f.tick, 2);
  }
}

TEST(FaultSchedule, ChaosReachesEveryProcessButNeverTheLauncher) {
  std::map<std::string, int> seen;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    for (const Fault& f : draw_chaos({seed, 4}, 30000)) ++seen[f.process];
  }
  EXPECT_EQ(seen.size(), match_process_names().size());
  for (const auto& [name, n] : seen) {
    EXPECT_TRUE(is_match_process(name));
    EXPECT_GT(n, 50) << name;  // 800 kills over 8 processes: ~100 each
  }
  EXPECT_FALSE(is_match_process("legged"));
  EXPECT_FALSE(is_match_process("launcher"));
}

TEST(FaultSchedule, TheScheduleMergesEveryFlagInTickOrder) {
  auto s = fault_schedule({"red-1@900", "worldsim@10"}, {"blue-3@500:250"}, "", 600);
  ASSERT_TRUE(s.ok()) << s.status().message();
  ASSERT_EQ(s->size(), 3u);
  EXPECT_EQ((*s)[0].process, "worldsim");
  EXPECT_EQ((*s)[1].process, "blue-3");
  EXPECT_EQ((*s)[1].kind, FaultKind::kFreeze);
  EXPECT_EQ((*s)[2].process, "red-1");
  auto chaos = fault_schedule({}, {}, "9:3", 30);
  ASSERT_TRUE(chaos.ok());
  EXPECT_EQ(*chaos, draw_chaos({9, 3}, 1500));
  expect_error(fault_schedule({"red-1@900", "bad"}, {}, "", 600).status(), "--kill: bad: ", "NAME@TICK");
  expect_error(fault_schedule({}, {"red-1@1"}, "", 600).status(), "--freeze: ", "");
  expect_error(fault_schedule({}, {}, "1:x", 600).status(), "--chaos: ", "");
}

}  // namespace
}  // namespace legged::launch
