// kickoff_pose: every robot in its own half, facing the goal it attacks,
// apart from the others, the kicking-off striker at the ball.
#include "common/field/kickoff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace legged {
namespace {

struct Placed {
  RobotId id;
  Pose2D pose;
};

// All six robots with red attacking yellow or not, and a kicking team.
std::vector<Placed> place_all(const FieldModel& field, bool red_attacks_yellow, TeamColour kicking) {
  std::vector<Placed> out;
  for (uint32_t wire = 0; wire < kMaxRobots; ++wire) {
    const RobotId id = *RobotId::from_wire(wire);
    const bool attacks_yellow = (id.team == TeamColour::kRed) == red_attacks_yellow;
    out.push_back({id, kickoff_pose(field, id, attacks_yellow, id.team == kicking)});
  }
  return out;
}

class KickoffPoseTest : public ::testing::TestWithParam<std::tuple<bool, TeamColour>> {};

TEST_P(KickoffPoseTest, EveryRobotInsideItsOwnHalfFacingTheTargetGoalAndApart) {
  const FieldModel field;
  const auto [red_attacks_yellow, kicking] = GetParam();
  const std::vector<Placed> all = place_all(field, red_attacks_yellow, kicking);
  for (const Placed& p : all) {
    SCOPED_TRACE(p.id.name());
    const bool attacks_yellow = (p.id.team == TeamColour::kRed) == red_attacks_yellow;
    EXPECT_TRUE(field.inside_field(p.pose.position()));
    // Own half: the half of the goal it defends (blue goal at -x when attacking yellow).
    if (attacks_yellow) {
      EXPECT_LT(p.pose.x_m, 0.0);
      EXPECT_NEAR(p.pose.heading_rad, 0.0, 1e-9);
    } else {
      EXPECT_GT(p.pose.x_m, 0.0);
      EXPECT_NEAR(std::abs(p.pose.heading_rad), kPi, 1e-9);
    }
    if (p.id.team != kicking) {
      EXPECT_GT(p.pose.position().norm(), 0.3) << "defender inside the centre circle";
    }
  }
  for (size_t i = 0; i < all.size(); ++i) {
    for (size_t j = i + 1; j < all.size(); ++j) {
      EXPECT_GT((all[i].pose.position() - all[j].pose.position()).norm(), 0.2)
          << all[i].id.name() << " and " << all[j].id.name() << " overlap";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothEndsBothKickers, KickoffPoseTest,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(TeamColour::kRed, TeamColour::kBlue)),
                         [](const auto& test) {
                           return std::string(std::get<0>(test.param) ? "RedAttacksYellow" : "RedAttacksBlue") +
                                  (std::get<1>(test.param) == TeamColour::kRed ? "_RedKicks" : "_BlueKicks");
                         });

TEST(KickoffPose, KickingOffStrikerStandsJustBehindTheCentreSpot) {
  const FieldModel field;
  const Pose2D red = kickoff_pose(field, {TeamColour::kRed, 2}, /*attacks_yellow=*/true, /*kicking_off=*/true);
  EXPECT_LT(red.x_m, -0.1);
  EXPECT_GT(red.x_m, -0.2);
  EXPECT_NEAR(red.y_m, 0.0, 1e-9);
  const Pose2D blue = kickoff_pose(field, {TeamColour::kBlue, 2}, /*attacks_yellow=*/false, /*kicking_off=*/true);
  EXPECT_GT(blue.x_m, 0.1);
  EXPECT_LT(blue.x_m, 0.2);
  // The ball at the centre lies straight ahead of the striker.
  EXPECT_GT(blue.to_relative({0.0, 0.0}).x, 0.1);
  EXPECT_NEAR(blue.to_relative({0.0, 0.0}).y, 0.0, 1e-9);
}

TEST(KickoffPose, GoalieStandsInFrontOfItsOwnGoalLineCentred) {
  const FieldModel field;
  const Pose2D g = kickoff_pose(field, {TeamColour::kBlue, 1}, /*attacks_yellow=*/true, /*kicking_off=*/false);
  EXPECT_NEAR(g.x_m, -field.half_length_m() + 0.2, 1e-9);
  EXPECT_NEAR(g.y_m, 0.0, 1e-9);
  EXPECT_TRUE(field.in_penalty_region(g.position(), GoalColour::kBlue));
}

TEST(KickoffPose, KickingTeamsPlayerThreeStaysOutOfTheCentre) {
  const FieldModel field;
  const Pose2D p3 = kickoff_pose(field, {TeamColour::kRed, 3}, true, true);
  EXPECT_EQ(p3.x_m, kickoff_pose(field, {TeamColour::kRed, 3}, true, false).x_m);
  EXPECT_GT(p3.position().norm(), 0.3);
}

}  // namespace
}  // namespace legged
