// RefereeCore's fouls and stoppages: stuck ball, illegal defender and its
// penalty, locked robots, driven by synthetic TruthViews.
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

TEST(NeutralSpots, AreTheCentreAndTheFourQuarterPoints) {
  const FieldModel field;  // 3 m x 2 m
  const std::vector<Vec2> spots = neutral_spots(field);
  ASSERT_EQ(spots.size(), 5u);
  EXPECT_DOUBLE_EQ(spots[0].x, 0.0);
  EXPECT_DOUBLE_EQ(spots[0].y, 0.0);
  const Vec2 corner = nearest_neutral_spot(field, {1.4, -0.9});
  EXPECT_DOUBLE_EQ(corner.x, 0.75);
  EXPECT_DOUBLE_EQ(corner.y, -0.5);
  const Vec2 centre = nearest_neutral_spot(field, {0.1, 0.1});
  EXPECT_DOUBLE_EQ(centre.x, 0.0);
  EXPECT_DOUBLE_EQ(centre.y, 0.0);
}

TEST(StuckBall, DroppedAtTheNearestNeutralSpotAfterNSecondsWithoutProgress) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 2.0;  // 50 ticks
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().ball_m = {1.0, 0.6};
  // The first played tick sets where the ball stands; 50 more without
  // progress drop it.
  for (int i = 0; i < 50; ++i) {
    const RefereeStep s = m.step();
    ASSERT_EQ(find_event(s, RefereeEventType::kDropball), nullptr) << "step " << i;
    // Jitter below the progress threshold is no progress.
    m.truth().ball_m = {1.0 + (i % 2) * 0.05, 0.6};
  }
  const RefereeStep s = m.step();
  const GameEvent* e = find_event(s, RefereeEventType::kDropball);
  ASSERT_NE(e, nullptr);
  const auto balls = controls_of(s, ControlKind::kPlaceBall);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_DOUBLE_EQ(balls[0].pose.x_m, 0.75);
  EXPECT_DOUBLE_EQ(balls[0].pose.y_m, 0.5);
  EXPECT_EQ(s.state.state, PlayState::kPlaying);
}

TEST(StuckBall, ProgressRestartsTheCount) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 2.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 200; ++i) {
    m.truth().ball_m = {-1.0 + 0.011 * i, 0.0};  // 0.275 m a second
    ASSERT_EQ(find_event(m.step(), RefereeEventType::kDropball), nullptr) << "step " << i;
  }
}

TEST(StuckBall, ZeroTimeDisablesIt) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 0.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 1000; ++i) m.step();
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kDropball), 0);
}

TEST(IllegalDefender, SecondDefenderPenalisedForThirtySecondsThenReturnedAtTheHalfwayLine) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 0.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  // Red attacks yellow: it defends the blue goal at -x. Red-1 is in first.
  m.truth().robots[0].pose = {-1.3, 0.0, 0.0};
  EXPECT_EQ(find_event(m.step(), RefereeEventType::kPenalized), nullptr);
  m.truth().robots[1].pose = {-1.2, 0.3, 0.0};
  const RefereeStep s = m.step();
  const GameEvent* e = find_event(s, RefereeEventType::kPenalized);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->robots, std::vector<int>{1});
  EXPECT_NE(e->detail.find("illegal defender"), std::string::npos) << e->detail;
  const auto off = controls_of(s, ControlKind::kSetActive);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].robot_wire_id, 1);
  EXPECT_FALSE(off[0].active);
  EXPECT_TRUE(s.state.teams[0].penalized[1]);
  EXPECT_DOUBLE_EQ(s.state.teams[0].penalty_remaining_s[1], 30.0);
  EXPECT_FALSE(s.state.teams[0].penalized[0]);

  // 30 s of game clock: 750 played ticks.
  for (int i = 1; i < 750; ++i) {
    const RefereeStep w = m.step();
    ASSERT_EQ(find_event(w, RefereeEventType::kUnpenalized), nullptr) << "tick " << i;
    ASSERT_TRUE(w.state.teams[0].penalized[1]);
    ASSERT_NEAR(w.state.teams[0].penalty_remaining_s[1], 30.0 - i * kTickS, 1e-9);
  }
  const RefereeStep back = m.step();
  const GameEvent* u = find_event(back, RefereeEventType::kUnpenalized);
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->robots, std::vector<int>{1});
  EXPECT_FALSE(back.state.teams[0].penalized[1]);
  EXPECT_DOUBLE_EQ(back.state.teams[0].penalty_remaining_s[1], 0.0);
  // Set active first, then placed: on the halfway line by the sideline, own half.
  ASSERT_EQ(back.controls.size(), 2u);
  EXPECT_EQ(back.controls[0].kind, ControlKind::kSetActive);
  EXPECT_TRUE(back.controls[0].active);
  EXPECT_EQ(back.controls[1].kind, ControlKind::kPlaceRobot);
  EXPECT_EQ(back.controls[1].robot_wire_id, 1);
  EXPECT_LT(back.controls[1].pose.x_m, 0.0);
  EXPECT_GT(back.controls[1].pose.x_m, -0.6);
  EXPECT_NEAR(back.controls[1].pose.y_m, m.field().half_width_m() - 0.2, 1e-9);
}

TEST(IllegalDefender, TheClockStopsThePenaltyTimerToo) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 0.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.order("p", "penalize", {"blue", "1"});
  m.order("x", "pause");
  for (int i = 0; i < 100; ++i) m.step();
  EXPECT_NEAR(m.core().state().teams[1].penalty_remaining_s[0], 30.0 - kTickS, 1e-9);
}

TEST(IllegalDefender, OneDefenderAndTheOtherTeamsRobotsAreAllowed) {
  RulesDef r = quick_rules();
  r.stuck_ball_s = 0.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().robots[0].pose = {-1.3, 0.0, 0.0};   // red goalie in its own region
  m.truth().robots[3].pose = {-1.2, 0.2, 0.0};   // blue attackers in red's region
  m.truth().robots[4].pose = {-1.1, -0.2, 0.0};
  for (int i = 0; i < 100; ++i) m.step();
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kPenalized), 0);
}

TEST(IllegalDefender, CanBeSwitchedOff) {
  RulesDef r = quick_rules();
  r.illegal_defender = false;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().robots[0].pose = {-1.3, 0.0, 0.0};
  m.truth().robots[1].pose = {-1.2, 0.3, 0.0};
  for (int i = 0; i < 10; ++i) m.step();
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kPenalized), 0);
}

TEST(IllegalDefender, APenalisedRobotIsLeftOffTheFieldAtKickoff) {
  RulesDef r = quick_rules();
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.order("p", "penalize", {"red", "3"});
  const RefereeStep s = m.order("k", "kickoff", {"blue"});
  for (const auto& c : controls_of(s, ControlKind::kPlaceRobot)) EXPECT_NE(c.robot_wire_id, 2);
  EXPECT_EQ(controls_of(s, ControlKind::kPlaceRobot).size(), 5u);
}

TEST(LockedRobots, TwoOpponentsCloseAndStillForLockedSecondsAreMovedApart) {
  RulesDef r = quick_rules();
  r.locked_s = 1.0;  // 25 ticks
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().robots[1].pose = {0.1, 0.0, 0.0};   // red-2
  m.truth().robots[4].pose = {0.3, 0.0, 3.0};   // blue-2, 0.2 m away
  for (int i = 1; i < 25; ++i) {
    ASSERT_EQ(find_event(m.step(), RefereeEventType::kRobotsSeparated), nullptr) << "tick " << i;
    m.truth().robots[1].pose.x_m = 0.1 + (i % 2) * 0.02;  // shoving, going nowhere
  }
  m.truth().robots[1].pose.x_m = 0.1;
  const RefereeStep s = m.step();
  const GameEvent* e = find_event(s, RefereeEventType::kRobotsSeparated);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->robots, (std::vector<int>{1, 4}));
  const auto placed = controls_of(s, ControlKind::kPlaceRobot);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[0].robot_wire_id, 1);
  EXPECT_NEAR(placed[0].pose.x_m, 0.0, 1e-9);
  EXPECT_EQ(placed[1].robot_wire_id, 4);
  EXPECT_NEAR(placed[1].pose.x_m, 0.4, 1e-9);
  EXPECT_DOUBLE_EQ(placed[1].pose.heading_rad, 3.0);
  EXPECT_GE(placed[1].pose.x_m - placed[0].pose.x_m, r.locked_distance_m);
}

TEST(LockedRobots, MovingTogetherOrTeammatesAreNotLocked) {
  RulesDef r = quick_rules();
  r.locked_s = 1.0;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().robots[0].pose = {0.0, 0.5, 0.0};  // red-1 and red-2 together: teammates
  m.truth().robots[1].pose = {0.1, 0.5, 0.0};
  for (int i = 0; i < 100; ++i) {
    // red-3 and blue-3 close but walking together down the field
    m.truth().robots[2].pose = {-1.0 + 0.01 * i, -0.5, 0.0};
    m.truth().robots[5].pose = {-0.8 + 0.01 * i, -0.5, 0.0};
    m.step();
  }
  EXPECT_EQ(count_events(m.core(), RefereeEventType::kRobotsSeparated), 0);
}

TEST(LockedRobots, SeparationStaysInsideTheField) {
  RulesDef r = quick_rules();
  r.locked_s = 0.4;
  TestMatch m(r);
  m.step_until(PlayState::kPlaying);
  m.truth().robots[0].pose = {0.0, 0.95, 0.0};
  m.truth().robots[3].pose = {0.0, 0.85, 0.0};
  for (int i = 0; i < 100; ++i) m.step();
  // Moved apart along the wall's normal and kept inside: separated once.
  ASSERT_EQ(count_events(m.core(), RefereeEventType::kRobotsSeparated), 1);
  EXPECT_LE(m.truth().robots[0].pose.y_m, m.field().half_width_m() - 0.15 + 1e-9);
  EXPECT_GE(m.truth().robots[0].pose.y_m - m.truth().robots[3].pose.y_m, r.locked_distance_m);
}

}  // namespace
}  // namespace legged::referee
