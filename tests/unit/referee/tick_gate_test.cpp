// The referee's tick gate: what it lets the referee decide, which commands
// it consumes, and the held markers it owes.
#include <gtest/gtest.h>

#include "referee/app/tick_gate.h"

namespace legged::referee {
namespace {

legged::msg::RefereeCommand command(const std::string& id, const std::string& verb, std::vector<std::string> args) {
  legged::msg::RefereeCommand c;
  c.command_id(id);
  c.verb(verb);
  for (auto& a : args) c.args().push_back(a);
  return c;
}

TEST(TickGate, UngatedDecidesEverythingAndConsumesNothing) {
  TickGate g(false);
  EXPECT_TRUE(g.may_decide(0));
  EXPECT_TRUE(g.may_decide(1000));
  EXPECT_FALSE(g.take(command("g", kGateVerb, {"5"}), -1));  // an unknown verb for the core
  EXPECT_TRUE(g.after(3).empty());
}

TEST(TickGate, HoldsUntilGrantedAndMarksTheGrantedTick) {
  TickGate g(true);
  EXPECT_FALSE(g.may_decide(0));
  EXPECT_TRUE(g.holding(0));
  EXPECT_FALSE(g.take(command("p", "pause", {}), -1));  // operator commands go to the core
  EXPECT_TRUE(g.take(command("g2", kGateVerb, {"2"}), -1));
  EXPECT_TRUE(g.may_decide(2));
  EXPECT_FALSE(g.may_decide(3));
  EXPECT_TRUE(g.after(0).empty());
  EXPECT_TRUE(g.after(1).empty());
  const auto marks = g.after(2);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].type().to_string(), "held");
  EXPECT_EQ(marks[0].tick(), 2);
  EXPECT_EQ(marks[0].command_id(), "g2");
  EXPECT_TRUE(g.holding(3));
}

TEST(TickGate, ARepeatedGateIsAnsweredAtOnceAndGrantsNeverShrink) {
  TickGate g(true);
  g.take(command("g5", kGateVerb, {"5"}), -1);
  for (int t = 0; t <= 5; ++t) g.after(t);
  EXPECT_TRUE(g.take(command("g5", kGateVerb, {"5"}), 5));  // a resend: its marker again
  const auto again = g.pending();
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].tick(), 5);
  g.take(command("g3", kGateVerb, {"3"}), 5);
  EXPECT_TRUE(g.may_decide(5));
  EXPECT_TRUE(g.take(command("bad", kGateVerb, {"x"}), 5));  // malformed: consumed, ignored
  EXPECT_FALSE(g.may_decide(6));
}

}  // namespace
}  // namespace legged::referee
