// RefereeCore's robot_lost order (the launcher's report that a robot's
// process died): the robot is out at once and returns, as a removed robot
// does, when its restarted process answers.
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

constexpr int kBlue2 = 4;

RulesDef calm_rules() {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 0.0;
  r.illegal_defender = false;
  r.locked_s = 0.0;
  return r;
}

TEST(RefereeRobotLost, ALostRobotIsInactiveAndOffTheFieldAtOnce) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep s = m.order("supervisor/blue-2/1", "robot_lost", {"blue", "2"}, "killed by signal 9 (SIGKILL)");
  ASSERT_EQ(s.answers.size(), 1u);
  EXPECT_TRUE(s.answers[0].applied) << s.answers[0].detail;
  EXPECT_EQ(s.answers[0].robots, std::vector<int>{kBlue2});
  EXPECT_FALSE(s.state.teams[1].active[1]);
  const auto off = controls_of(s, ControlKind::kSetActive);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].robot_wire_id, kBlue2);
  EXPECT_FALSE(off[0].active);
  const GameEvent* e = find_event(s, RefereeEventType::kRobotLost);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->robots, std::vector<int>{kBlue2});
  EXPECT_NE(e->detail.find("SIGKILL"), std::string::npos) << e->detail;
}

TEST(RefereeRobotLost, ItReturnsAtThePenaltyReturnSpotWhenItsRestartAnswers) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  m.order("l1", "robot_lost", {"blue", "2"}, "exited with code 3");
  // Dead: it does not answer. No robot_inactive on top of the loss.
  m.truth().robots[kBlue2].answered = false;
  for (int i = 0; i < 20; ++i) {
    const RefereeStep s = m.step();
    EXPECT_FALSE(s.state.teams[1].active[1]);
    EXPECT_EQ(find_event(s, RefereeEventType::kRobotReturned), nullptr);
  }
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kRobotInactive), 0);
  // Its restart answers.
  m.truth().robots[kBlue2].answered = true;
  const RefereeStep back = m.step();
  EXPECT_TRUE(back.state.teams[1].active[1]);
  ASSERT_NE(find_event(back, RefereeEventType::kRobotReturned), nullptr);
  const auto on = controls_of(back, ControlKind::kSetActive);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_TRUE(on[0].active);
  const auto place = controls_of(back, ControlKind::kPlaceRobot);
  ASSERT_EQ(place.size(), 1u);
  const Pose2D expected = return_pose(m.field(), *RobotId::from_wire(kBlue2), back.state.teams[1].attacks_yellow);
  EXPECT_DOUBLE_EQ(place[0].pose.x_m, expected.x_m);
  EXPECT_DOUBLE_EQ(place[0].pose.y_m, expected.y_m);
  EXPECT_GT(place[0].pose.x_m, 0.0);  // blue's own half in the first half
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kRobotReturned), 1);
}

TEST(RefereeRobotLost, AnAnswerInTheStepOfTheLossDoesNotCountAsTheReturn) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  // The truth of the step the order is applied in still shows the answer
  // the robot gave before it died.
  const RefereeStep s = m.order("l1", "robot_lost", {"red", "3"});
  EXPECT_EQ(find_event(s, RefereeEventType::kRobotReturned), nullptr);
  EXPECT_FALSE(s.state.teams[0].active[2]);
  // From the next step on, an answer is its restart's.
  EXPECT_NE(find_event(m.step(), RefereeEventType::kRobotReturned), nullptr);
}

TEST(RefereeRobotLost, ALostRobotIsLeftOutOfKickOffPlacement) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  m.order("l1", "robot_lost", {"blue", "2"});
  m.truth().robots[kBlue2].answered = false;
  const RefereeStep k = m.order("k1", "kickoff", {"red"});
  for (const ControlRequest& c : controls_of(k, ControlKind::kPlaceRobot)) EXPECT_NE(c.robot_wire_id, kBlue2);
  EXPECT_EQ(controls_of(k, ControlKind::kPlaceRobot).size(), 5u);
}

TEST(RefereeRobotLost, APenalisedLostRobotStaysOffUntilItsPenaltyEnds) {
  RulesDef rules = calm_rules();
  rules.penalty_s = 1.0;  // 25 ticks
  TestMatch m(rules);
  m.step_until(PlayState::kPlaying);
  m.order("p1", "penalize", {"blue", "2"}, "pushing");
  m.order("l1", "robot_lost", {"blue", "2"});
  m.truth().robots[kBlue2].answered = false;
  m.step();
  m.truth().robots[kBlue2].answered = true;
  const RefereeStep back = m.step();
  ASSERT_NE(find_event(back, RefereeEventType::kRobotReturned), nullptr);
  EXPECT_TRUE(controls_of(back, ControlKind::kPlaceRobot).empty());
  EXPECT_TRUE(back.state.teams[1].penalized[1]);
  RefereeStep s;
  for (int i = 0; i < 40 && s.events.empty(); ++i) s = m.step();
  ASSERT_NE(find_event(s, RefereeEventType::kUnpenalized), nullptr);
  EXPECT_EQ(controls_of(s, ControlKind::kPlaceRobot).size(), 1u);
}

TEST(RefereeRobotLost, BadRobotsAndAFinishedMatchAreRejectedAndChangeNothing) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  for (const auto& args : std::vector<std::vector<std::string>>{{"green", "2"}, {"blue", "4"}, {"blue"}}) {
    const RefereeStep s = m.order("bad" + std::to_string(args.size()) + args[0], "robot_lost", args);
    ASSERT_EQ(s.answers.size(), 1u);
    EXPECT_FALSE(s.answers[0].applied);
    EXPECT_TRUE(s.controls.empty());
    for (int p = 0; p < 3; ++p) EXPECT_TRUE(s.state.teams[1].active[p]);
  }
  m.order("f", "state", {"finished"});
  const RefereeStep late = m.order("l1", "robot_lost", {"blue", "2"});
  EXPECT_FALSE(late.answers[0].applied);
  EXPECT_EQ(late.answers[0].detail.rfind("illegal in this state", 0), 0u) << late.answers[0].detail;
}

TEST(RefereeRobotLost, AResentLossIsAnsweredButAppliedOnce) {
  TestMatch m(calm_rules());
  m.step_until(PlayState::kPlaying);
  m.order("l1", "robot_lost", {"blue", "2"});
  m.truth().robots[kBlue2].answered = false;
  const RefereeStep again = m.order("l1", "robot_lost", {"blue", "2"});
  ASSERT_EQ(again.answers.size(), 1u);
  EXPECT_TRUE(again.answers[0].applied);
  EXPECT_TRUE(again.controls.empty());
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kRobotLost), 1);
}

}  // namespace
}  // namespace legged::referee
