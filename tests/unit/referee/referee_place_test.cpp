// RefereeCore's `place` orders: the ball or one robot put where the
// operator says through one control, with the usual ack/reject rules.
#include <gtest/gtest.h>

#include "referee/rules/referee_core.h"
#include "tests/unit/referee/referee_test_match.h"

namespace legged::referee {
namespace {

using testing::controls_of;
using testing::find_event;
using testing::quick_rules;
using testing::TestMatch;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(RefereePlace, PlaceBallSendsOnePlacementAndAnEvent) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const RefereeStep s = m.order("b1", "place", {"ball", "0.75", "-0.25"});
  ASSERT_EQ(s.answers.size(), 1u);
  EXPECT_TRUE(s.answers[0].applied) << s.answers[0].detail;
  const auto placed = controls_of(s, ControlKind::kPlaceBall);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_DOUBLE_EQ(placed[0].pose.x_m, 0.75);
  EXPECT_DOUBLE_EQ(placed[0].pose.y_m, -0.25);
  ASSERT_NE(find_event(s, RefereeEventType::kPlaced), nullptr);
  EXPECT_EQ(s.controls.size(), 1u);
}

const int kBlue2 = RobotId{TeamColour::kBlue, 2}.wire();

TEST(RefereePlace, PlaceRobotNormalisesTheHeading) {
  TestMatch m(quick_rules());
  m.step();  // READY
  const RefereeStep s = m.order("r1", "place", {"blue", "2", "-0.3", "0.4", "4.0"});
  ASSERT_EQ(s.answers.size(), 1u);
  ASSERT_TRUE(s.answers[0].applied) << s.answers[0].detail;
  const auto placed = controls_of(s, ControlKind::kPlaceRobot);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].robot_wire_id, kBlue2);
  EXPECT_DOUBLE_EQ(placed[0].pose.x_m, -0.3);
  EXPECT_NEAR(placed[0].pose.heading_rad, 4.0 - 2 * 3.14159265358979, 1e-9);
  EXPECT_EQ(s.answers[0].robots, std::vector<int>{kBlue2});
}

TEST(RefereePlace, BadPlacementsAreRejectedAndChangeNothing) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"ball", "0.2"}, "bad arguments"},
      {{"ball", "x", "0"}, "bad arguments"},
      {{"ball", "nan", "0"}, "bad arguments"},
      {{"ball", "1.6", "0"}, "bad arguments"},
      {{"ball", "0", "-1.01"}, "bad arguments"},
      {{"green", "1", "0", "0", "0"}, "unknown robot"},
      {{"red", "4", "0", "0", "0"}, "unknown robot"},
      {{"red", "1", "0", "0"}, "bad arguments"},
  };
  int n = 0;
  for (const auto& [args, prefix] : cases) {
    const RefereeStep s = m.order("bad" + std::to_string(n++), "place", args);
    ASSERT_EQ(s.answers.size(), 1u);
    EXPECT_FALSE(s.answers[0].applied);
    EXPECT_TRUE(starts_with(s.answers[0].detail, prefix)) << s.answers[0].detail;
    EXPECT_TRUE(controls_of(s, ControlKind::kPlaceBall).empty());
    EXPECT_TRUE(controls_of(s, ControlKind::kPlaceRobot).empty());
    EXPECT_EQ(find_event(s, RefereeEventType::kPlaced), nullptr);
  }
}

TEST(RefereePlace, APenalizedRobotCannotBePlacedAndNothingAfterTheMatch) {
  TestMatch m(quick_rules());
  m.step_until(PlayState::kPlaying);
  m.order("p", "penalize", {"red", "3"});
  RefereeStep s = m.order("r", "place", {"red", "3", "0", "0", "0"});
  EXPECT_FALSE(s.answers[0].applied);
  EXPECT_TRUE(starts_with(s.answers[0].detail, "illegal in this state")) << s.answers[0].detail;
  m.order("f", "state", {"finished"});
  s = m.order("b", "place", {"ball", "0", "0"});
  EXPECT_FALSE(s.answers[0].applied);
  EXPECT_TRUE(starts_with(s.answers[0].detail, "illegal in this state")) << s.answers[0].detail;
}

TEST(RefereePlace, APlacedBallRestartsTheStuckBallCount) {
  RulesDef rules = quick_rules();
  rules.stuck_ball_s = 1.0;  // 25 ticks
  TestMatch m(rules);
  m.step_until(PlayState::kPlaying);
  for (int i = 0; i < 20; ++i) ASSERT_EQ(find_event(m.step(), RefereeEventType::kDropball), nullptr);
  m.order("b", "place", {"ball", "0.04", "0"});  // within progress distance: no progress by itself
  for (int i = 0; i < 20; ++i) ASSERT_EQ(find_event(m.step(), RefereeEventType::kDropball), nullptr) << i;
  bool dropped = false;
  for (int i = 0; i < 10 && !dropped; ++i) dropped = find_event(m.step(), RefereeEventType::kDropball) != nullptr;
  EXPECT_TRUE(dropped);
}

}  // namespace
}  // namespace legged::referee
