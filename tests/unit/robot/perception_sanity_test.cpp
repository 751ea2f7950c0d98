// The recognition sanity checks of robot/perception/sanity_checks.h, each
// with a case that passes and one that fails, and their effect in perceive():
// a goal must stand on the carpet and be shaped like one, an orange blob
// that is mostly red is no ball, and one touching the yellow goal must sit
// on the carpet.
#include <gtest/gtest.h>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "robot/perception/perceive.h"
#include "robot/perception/sanity_checks.h"
#include "tests/unit/robot/box_blob.h"

namespace legged::robot {
namespace {

constexpr int kW = 88, kH = 60;

constexpr auto box = testing::box_blob;

TEST(PerceptionSanity, SitsOnGreen) {
  const Blob goal = box(ColourClass::kYellow, 30, 20, 50, 30, 200);
  EXPECT_TRUE(sits_on_green({goal, box(ColourClass::kFieldGreen, 0, 31, 87, 59, 2000)}, 0, kH));  // just below
  EXPECT_TRUE(sits_on_green({goal, box(ColourClass::kFieldGreen, 0, 26, 87, 59, 2000)}, 0, kH));  // around the bottom
  EXPECT_TRUE(sits_on_green({box(ColourClass::kYellow, 30, 40, 50, 59, 300)}, 0, kH));            // cut by the bottom
  EXPECT_FALSE(sits_on_green({goal}, 0, kH));                                                     // no carpet
  EXPECT_FALSE(sits_on_green({goal, box(ColourClass::kFieldGreen, 0, 40, 87, 59, 2000)}, 0, kH));  // carpet far below
  EXPECT_FALSE(sits_on_green({goal, box(ColourClass::kFieldGreen, 60, 31, 87, 59, 500)}, 0, kH));  // beside, not below
  EXPECT_FALSE(sits_on_green({goal, box(ColourClass::kGreen, 0, 31, 87, 59, 2000)}, 0, kH));       // beacon green
}

TEST(PerceptionSanity, GoalShape) {
  EXPECT_TRUE(goal_shape_plausible(box(ColourClass::kBlue, 20, 20, 60, 40, 800), kW, kH));   // 2:1
  EXPECT_FALSE(goal_shape_plausible(box(ColourClass::kBlue, 40, 10, 45, 40, 150), kW, kH));  // tall and thin
  EXPECT_TRUE(goal_shape_plausible(box(ColourClass::kBlue, 0, 10, 5, 40, 150), kW, kH));     // cut: not judged
}

TEST(PerceptionSanity, MoreRedThanOrange) {
  const Blob orange = box(ColourClass::kOrange, 40, 30, 45, 35, 20);
  EXPECT_TRUE(more_red_than_orange({orange, box(ColourClass::kRobotRed, 35, 25, 50, 40, 120)}, 0));
  EXPECT_FALSE(more_red_than_orange({orange, box(ColourClass::kRobotRed, 35, 25, 50, 40, 10)}, 0));
  EXPECT_FALSE(more_red_than_orange({orange, box(ColourClass::kRobotRed, 60, 25, 70, 40, 120)}, 0));  // elsewhere
}

TEST(PerceptionSanity, NearYellowGoal) {
  const Blob orange = box(ColourClass::kOrange, 40, 30, 45, 35, 20);
  EXPECT_TRUE(near_yellow_goal({orange, box(ColourClass::kYellow, 46, 20, 70, 34, 300)}, 0));
  EXPECT_FALSE(near_yellow_goal({orange, box(ColourClass::kYellow, 60, 20, 80, 34, 300)}, 0));
  EXPECT_FALSE(near_yellow_goal({orange, box(ColourClass::kBlue, 46, 20, 70, 34, 300)}, 0));
}

struct Models {
  RobotModel model;
  FieldModel field;
};

TEST(PerceptionSanity, GoalWithoutCarpetOrOfTheWrongShapeIsNotSeen) {
  const Models m;
  JointAngles head;
  const Blob goal = box(ColourClass::kBlue, 20, 22, 60, 36, 560);
  const Blob carpet = box(ColourClass::kFieldGreen, 0, 37, 87, 59, 1900);
  EXPECT_TRUE(perceive({goal, carpet}, head, m.model, m.field).blue_goal.seen);
  EXPECT_FALSE(perceive({goal}, head, m.model, m.field).blue_goal.seen);
  const Blob thin = box(ColourClass::kBlue, 40, 10, 44, 36, 130);
  EXPECT_FALSE(perceive({thin, carpet}, head, m.model, m.field).blue_goal.seen);
}

TEST(PerceptionSanity, RedOrangeAndOffCarpetOrangeByTheYellowGoalAreNoBall) {
  const Models m;
  JointAngles head;
  const Blob ball = box(ColourClass::kOrange, 40, 40, 45, 45, 28);
  const Blob carpet = box(ColourClass::kFieldGreen, 0, 30, 87, 59, 2000);
  ASSERT_TRUE(perceive({ball, carpet}, head, m.model, m.field).ball.seen);
  const Blob uniform = box(ColourClass::kRobotRed, 36, 36, 50, 50, 150);
  EXPECT_FALSE(perceive({ball, carpet, uniform}, head, m.model, m.field).ball.seen);
  // Beside the yellow goal: with the carpet under it still a ball, without not.
  const Blob yellow = box(ColourClass::kYellow, 46, 34, 80, 44, 300);
  EXPECT_TRUE(perceive({ball, carpet, yellow}, head, m.model, m.field).ball.seen);
  EXPECT_FALSE(perceive({ball, yellow}, head, m.model, m.field).ball.seen);
}

}  // namespace
}  // namespace legged::robot
