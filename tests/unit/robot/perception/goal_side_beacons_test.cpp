// The seed's goal check "not to the left of left side beacons nor to the
// right of right side beacons" (4.2.2): the predicate, and perceive()
// refusing a goal-shaped blob outside a beacon seen in the same image.
#include <gtest/gtest.h>

#include "common/config/config_paths.h"
#include "robot/perception/perceive.h"
#include "robot/perception/sanity_checks.h"
#include "tests/unit/robot/box_blob.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::robot {
namespace {

struct Fixture {
  RobotModel model = *RobotModel::load(config_dir() + "/robot.yaml");
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");

  // A beacon index on the given side (+1 left, -1 right) of `goal`.
  int beacon_on_side(GoalColour goal, int side) const {
    const Vec2 g = field.goal_centre_m(goal);
    const Vec2 left{-g.y, g.x};
    for (int i = 0; i < static_cast<int>(field.beacons().size()); ++i) {
      if (field.beacons()[i].position_m.dot(left) * side > 0.0) return i;
    }
    return -1;
  }
};

TEST(GoalSideBeacons, GoalMustLieBetweenTheSideBeacons) {
  Fixture f;
  for (GoalColour goal : {GoalColour::kYellow, GoalColour::kBlue}) {
    const int left = f.beacon_on_side(goal, +1), right = f.beacon_on_side(goal, -1);
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    EXPECT_TRUE(within_side_beacons(0.0, goal, f.field, {{left, 0.3}, {right, -0.3}}));
    EXPECT_TRUE(within_side_beacons(0.0, goal, f.field, {}));
    EXPECT_FALSE(within_side_beacons(0.4, goal, f.field, {{left, 0.3}}));    // left of a left beacon
    EXPECT_FALSE(within_side_beacons(-0.4, goal, f.field, {{right, -0.3}}));  // right of a right one
    EXPECT_TRUE(within_side_beacons(-0.4, goal, f.field, {{left, 0.3}}));
  }
  // The two goals have opposite left sides.
  const int yellow_left = f.beacon_on_side(GoalColour::kYellow, +1);
  EXPECT_FALSE(within_side_beacons(0.4, GoalColour::kYellow, f.field, {{yellow_left, 0.3}}));
  EXPECT_TRUE(within_side_beacons(0.4, GoalColour::kBlue, f.field, {{yellow_left, 0.3}}));
}

constexpr auto blob = testing::full_box_blob;

TEST(GoalSideBeacons, PerceiveRefusesAGoalOutsideABeacon) {
  Fixture f;
  JointAngles head;
  // A beacon on the yellow goal's right side, drawn left of the image
  // centre; a goal-shaped yellow blob right of it is outside, one left of
  // it is not.
  const int right = f.beacon_on_side(GoalColour::kYellow, -1);
  const Beacon& b = f.field.beacons()[right];
  const Blob top = blob(b.top, 30, 14, 33, 18), bottom = blob(b.bottom, 30, 19, 33, 23);
  const Blob carpet = blob(ColourClass::kFieldGreen, 0, 31, 87, 59);
  const Blob goal_right = blob(ColourClass::kYellow, 50, 24, 65, 31);
  const Blob goal_left = blob(ColourClass::kYellow, 4, 24, 19, 31);
  const Percepts refused = perceive({top, bottom, goal_right, carpet}, head, f.model, f.field, testing::committed_robot_distance());
  ASSERT_EQ(refused.beacons.size(), 1u);
  EXPECT_EQ(refused.beacons[0].beacon_index, right);
  EXPECT_FALSE(refused.yellow_goal.seen);
  // Without the beacon the same blob is a goal; left of the beacon too.
  EXPECT_TRUE(perceive({goal_right, carpet}, head, f.model, f.field, testing::committed_robot_distance()).yellow_goal.seen);
  EXPECT_TRUE(perceive({top, bottom, goal_left, carpet}, head, f.model, f.field, testing::committed_robot_distance()).yellow_goal.seen);
}

}  // namespace
}  // namespace legged::robot
