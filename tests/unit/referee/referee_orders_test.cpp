// RefereeCore's operator orders (RefereeCommand verbs): each is answered,
// applied at the step it is passed to, at most once per id.
#include <gtest/gtest.h>

#include "referee/rules/referee_core.h"
#include "tests/unit/referee/referee_test_match.h"

namespace legged::referee {
namespace {

using testing::controls_of;
using testing::count_events;
using testing::find_event;
using testing::quick_rules;
using testing::TestMatch;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

OrderAnswer only_answer(const RefereeStep& s) {
  EXPECT_EQ(s.answers.size(), 1u);
  return s.answers.empty() ? OrderAnswer{} : s.answers[0];
}

TEST(RefereeOrders, PauseStopsTheClockAndResumeStartsIt) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 10; ++i) m.step();
  const RefereeStep p = m.order("c1", "pause");
  const OrderAnswer a = only_answer(p);
  EXPECT_TRUE(a.applied) << a.detail;
  EXPECT_EQ(a.command_id, "c1");
  EXPECT_EQ(a.tick, p.state.tick);
  EXPECT_EQ(controls_of(p, ControlKind::kPause).size(), 1u);
  EXPECT_TRUE(p.state.paused);
  EXPECT_NE(find_event(p, RefereeEventType::kPaused), nullptr);
  const double clock = p.state.half_remaining_s;
  const int64_t played = m.core().playing_ticks();
  for (int i = 0; i < 50; ++i) {
    const RefereeStep s = m.step();
    ASSERT_DOUBLE_EQ(s.state.half_remaining_s, clock);
    ASSERT_TRUE(s.state.paused);
  }
  EXPECT_EQ(m.core().playing_ticks(), played);
  EXPECT_FALSE(m.core().clock_running());
  // Pausing twice is illegal.
  EXPECT_TRUE(starts_with(only_answer(m.order("c2", "pause")).detail, "illegal in this state"));

  const RefereeStep r = m.order("c3", "resume");
  EXPECT_TRUE(only_answer(r).applied);
  EXPECT_EQ(controls_of(r, ControlKind::kResume).size(), 1u);
  EXPECT_FALSE(r.state.paused);
  EXPECT_DOUBLE_EQ(r.state.half_remaining_s, clock);  // the tick before was still paused
  EXPECT_NEAR(m.step().state.half_remaining_s, clock - kTickS, 1e-9);
  EXPECT_FALSE(only_answer(m.order("c4", "resume")).applied);
}

TEST(RefereeOrders, PauseAlsoHoldsReadyAndSet) {
  TestMatch m(quick_rules());
  m.step();  // READY
  m.order("p", "pause");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(m.step().state.state, PlayState::kReady);
  m.order("r", "resume");
  EXPECT_EQ(m.step_until(PlayState::kPlaying, 20).state.state, PlayState::kPlaying);
}

TEST(RefereeOrders, GoalCommandScoresAndTheOtherTeamKicksOff) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep s = m.order("g1", "goal", {"blue"});
  EXPECT_TRUE(only_answer(s).applied) << only_answer(s).detail;
  EXPECT_EQ(s.state.teams[1].score, 1);
  EXPECT_EQ(s.state.teams[0].score, 0);
  EXPECT_EQ(s.state.kickoff_team, TeamColour::kRed);
  const GameEvent* e = find_event(s, RefereeEventType::kGoal);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->team, TeamColour::kBlue);
  // Celebration, then READY with red kicking off.
  EXPECT_FALSE(m.core().clock_running());
  m.step_until(PlayState::kReady, 20);
  // By team name: unsw plays red.
  m.step_until(PlayState::kPlaying);
  EXPECT_TRUE(only_answer(m.order("g2", "goal", {"unsw"})).applied);
  EXPECT_EQ(m.core().state().teams[0].score, 1);
}

TEST(RefereeOrders, GoalOutsidePlayingIsRejectedAndChangesNothing) {
  TestMatch m(quick_rules());
  m.step();  // READY
  const RefereeStep s = m.order("g", "goal", {"red"});
  const OrderAnswer a = only_answer(s);
  EXPECT_FALSE(a.applied);
  EXPECT_TRUE(starts_with(a.detail, "illegal in this state")) << a.detail;
  EXPECT_EQ(s.state.teams[0].score, 0);
  EXPECT_TRUE(s.events.empty());
  EXPECT_TRUE(s.controls.empty());
}

TEST(RefereeOrders, PenalizeAndUnpenalize) {
  RulesDef rules = quick_rules();
  rules.stuck_ball_s = 0.0;
  TestMatch m(rules);
  m.step_until(PlayState::kPlaying);
  const RefereeStep p = m.order("p1", "penalize", {"blue", "3"}, "pushing");
  const OrderAnswer a = only_answer(p);
  EXPECT_TRUE(a.applied) << a.detail;
  EXPECT_EQ(a.robots, std::vector<int>{5});
  const GameEvent* e = find_event(p, RefereeEventType::kPenalized);
  ASSERT_NE(e, nullptr);
  EXPECT_NE(e->detail.find("pushing"), std::string::npos) << e->detail;
  EXPECT_TRUE(p.state.teams[1].penalized[2]);
  EXPECT_DOUBLE_EQ(p.state.teams[1].penalty_remaining_s[2], 30.0);
  ASSERT_EQ(controls_of(p, ControlKind::kSetActive).size(), 1u);
  EXPECT_FALSE(controls_of(p, ControlKind::kSetActive)[0].active);

  EXPECT_TRUE(starts_with(only_answer(m.order("p2", "penalize", {"blue", "3"})).detail, "illegal in this state"));
  for (int i = 0; i < 10; ++i) m.step();
  const RefereeStep u = m.order("u1", "unpenalize", {"cmu", "3"});
  EXPECT_TRUE(only_answer(u).applied) << only_answer(u).detail;
  EXPECT_FALSE(u.state.teams[1].penalized[2]);
  EXPECT_DOUBLE_EQ(u.state.teams[1].penalty_remaining_s[2], 0.0);
  ASSERT_EQ(u.controls.size(), 2u);
  EXPECT_EQ(u.controls[0].kind, ControlKind::kSetActive);
  EXPECT_TRUE(u.controls[0].active);
  EXPECT_EQ(u.controls[1].kind, ControlKind::kPlaceRobot);
  EXPECT_GT(u.controls[1].pose.x_m, 0.0);  // blue's own half is +x in the first half
  EXPECT_NE(find_event(u, RefereeEventType::kUnpenalized), nullptr);
  EXPECT_TRUE(starts_with(only_answer(m.order("u2", "unpenalize", {"blue", "3"})).detail, "illegal in this state"));
}

TEST(RefereeOrders, UnknownRobotsAndVerbsAreRejected) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep s = m.step({{"a", "penalize", {"green", "2"}, ""},
                                {"b", "penalize", {"red", "4"}, ""},
                                {"c", "dance", {}, ""},
                                {"d", "goal", {}, ""},
                                {"", "pause", {}, ""}});
  ASSERT_EQ(s.answers.size(), 5u);
  EXPECT_TRUE(starts_with(s.answers[0].detail, "unknown robot")) << s.answers[0].detail;
  EXPECT_TRUE(starts_with(s.answers[1].detail, "unknown robot")) << s.answers[1].detail;
  EXPECT_TRUE(starts_with(s.answers[2].detail, "unknown verb")) << s.answers[2].detail;
  EXPECT_TRUE(starts_with(s.answers[3].detail, "bad arguments")) << s.answers[3].detail;
  EXPECT_TRUE(starts_with(s.answers[4].detail, "bad arguments")) << s.answers[4].detail;
  for (const auto& a : s.answers) EXPECT_FALSE(a.applied);
  EXPECT_FALSE(s.state.paused);
  EXPECT_EQ(s.answers[2].command_id, "c");
  EXPECT_EQ(s.answers[2].verb, "dance");
}

TEST(RefereeOrders, ManualMatchWaitsInInitialAndIllegalStateChangesAreRejected) {
  RulesDef r = quick_rules();
  r.auto_start = false;
  TestMatch m(r);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(m.step().state.state, PlayState::kInitial);
  const OrderAnswer bad = only_answer(m.order("s1", "state", {"playing"}));
  EXPECT_FALSE(bad.applied);
  EXPECT_TRUE(starts_with(bad.detail, "illegal in this state")) << bad.detail;
  EXPECT_EQ(m.core().state().state, PlayState::kInitial);
  EXPECT_FALSE(only_answer(m.order("s1b", "state", {"halftime"})).applied);

  const RefereeStep ready = m.order("s2", "state", {"ready"});
  EXPECT_TRUE(only_answer(ready).applied);
  EXPECT_EQ(ready.state.state, PlayState::kReady);
  EXPECT_NE(find_event(ready, RefereeEventType::kKickoff), nullptr);
  EXPECT_EQ(controls_of(ready, ControlKind::kPlaceRobot).size(), 6u);
  EXPECT_EQ(only_answer(m.order("s3", "state", {"set"})).applied, true);
  EXPECT_EQ(m.core().state().state, PlayState::kSet);
  const RefereeStep play = m.order("s4", "state", {"playing"});
  EXPECT_EQ(play.state.state, PlayState::kPlaying);
  const double clock = play.state.half_remaining_s;
  EXPECT_NEAR(m.step().state.half_remaining_s, clock - kTickS, 1e-9);
  EXPECT_FALSE(only_answer(m.order("s5", "state", {"set"})).applied);

  const RefereeStep fin = m.order("s6", "state", {"finished"});
  EXPECT_TRUE(only_answer(fin).applied);
  EXPECT_TRUE(m.core().finished());
  EXPECT_EQ(controls_of(fin, ControlKind::kEnd).size(), 1u);
  const OrderAnswer after = only_answer(m.order("s7", "pause"));
  EXPECT_FALSE(after.applied);
}

TEST(RefereeOrders, KickoffOrderChoosesTheKickingTeam) {
  RulesDef r = quick_rules();
  r.auto_start = false;
  TestMatch m(r);
  m.step();
  const RefereeStep k = m.order("k", "kickoff", {"blue"});
  EXPECT_TRUE(only_answer(k).applied);
  EXPECT_EQ(k.state.state, PlayState::kReady);
  EXPECT_EQ(k.state.kickoff_team, TeamColour::kBlue);
}

TEST(RefereeOrders, DropballPutsTheBallOnTheNearestNeutralSpot) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  m.truth().ball_m = {-1.2, -0.8};
  const RefereeStep s = m.order("d", "dropball");
  EXPECT_TRUE(only_answer(s).applied);
  const auto b = controls_of(s, ControlKind::kPlaceBall);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_DOUBLE_EQ(b[0].pose.x_m, -0.75);
  EXPECT_DOUBLE_EQ(b[0].pose.y_m, -0.5);
}

TEST(RefereeOrders, ADuplicateIdIsAppliedOnceAndGetsTheOriginalAnswer) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep first = m.order("same", "goal", {"red"});
  ASSERT_TRUE(only_answer(first).applied);
  m.step();
  // Resent later, and twice in one step: never applied again.
  const RefereeStep again = m.step({{"same", "goal", {"red"}, ""}, {"same", "goal", {"red"}, ""}});
  ASSERT_EQ(again.answers.size(), 2u);
  for (const OrderAnswer& a : again.answers) {
    EXPECT_TRUE(a.applied);
    EXPECT_EQ(a.tick, first.answers[0].tick);
    EXPECT_EQ(a.detail, first.answers[0].detail);
  }
  EXPECT_EQ(m.core().state().teams[0].score, 1);
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kGoal), 1);
  // A rejected id stays rejected, even when it would now be legal.
  m.order("later", "resume");
  m.order("p", "pause");
  EXPECT_FALSE(only_answer(m.step({{"later", "resume", {}, ""}})).applied);
  EXPECT_TRUE(m.core().state().paused);
  EXPECT_EQ(m.core().answers().size(), 3u);
}

TEST(RefereeOrders, StatusAnswersWithTheGameAndChangesNothing) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep s = m.order("st", "status");
  const OrderAnswer a = only_answer(s);
  EXPECT_TRUE(a.applied);
  EXPECT_NE(a.detail.find("playing"), std::string::npos) << a.detail;
  EXPECT_NE(a.detail.find("unsw 0-0 cmu"), std::string::npos) << a.detail;
  EXPECT_TRUE(s.controls.empty());
  EXPECT_TRUE(s.events.empty());
}

TEST(RefereeOrders, TheOldStepSignatureStillWorks) {
  TestMatch m(quick_rules());
  TruthView t;
  t.tick = 0;
  EXPECT_EQ(m.core().step(t).state.state, PlayState::kReady);
}

}  // namespace
}  // namespace legged::referee
