// The recognition sanity checks of robot/perception/sanity_checks.h, each
// with a case that passes and one that fails, and their effect in perceive():
// a goal must stand on the carpet and be shaped like one, an orange blob
// that is mostly red is no ball, and one touching the yellow goal must sit
// on the carpet.
#include <gtest/gtest.h>

#include <cmath>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "robot/perception/perceive.h"
#include "robot/perception/sanity_checks.h"
#include "tests/unit/robot/box_blob.h"
#include "tests/unit/robot/committed_robot_distance.h"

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

// A camera 0.12 m up, balls of radius 0.04 m, a field reaching 4 m: the
// ray to a ball centre 4 m away dips atan(0.08 / 4) below the horizontal.
TEST(PerceptionSanity, BallRayMeetsCarpetWithinTheFieldsReach) {
  const double limit = std::atan2(0.08, 4.0), pixel = 0.01;
  EXPECT_TRUE(ball_ray_meets_carpet(0.3, pixel, 0.12, 0.04, 4.0));
  EXPECT_TRUE(ball_ray_meets_carpet(limit - 0.5 * pixel, pixel, 0.12, 0.04, 4.0));   // within one pixel of it
  EXPECT_FALSE(ball_ray_meets_carpet(limit - 1.5 * pixel, pixel, 0.12, 0.04, 4.0));  // beyond the field
  EXPECT_FALSE(ball_ray_meets_carpet(0.0, pixel, 0.12, 0.04, 4.0));                  // the horizon
  EXPECT_FALSE(ball_ray_meets_carpet(-0.2, pixel, 0.12, 0.04, 4.0));                 // above it
  EXPECT_TRUE(ball_ray_meets_carpet(-0.2, pixel, 0.03, 0.04, 4.0));  // a camera below the ball plane
  FieldModel field;
  const FieldDef& d = field.def();
  EXPECT_DOUBLE_EQ(ball_reach_m(field), std::hypot(d.length_m + 2 * d.goal_depth_m, d.width_m));
}

TEST(PerceptionSanity, GoalShape) {
  EXPECT_TRUE(goal_shape_plausible(box(ColourClass::kBlue, 20, 20, 60, 40, 800), kW, kH));   // 2:1
  EXPECT_FALSE(goal_shape_plausible(box(ColourClass::kBlue, 40, 10, 45, 40, 150), kW, kH));  // tall and thin
  EXPECT_TRUE(goal_shape_plausible(box(ColourClass::kBlue, 0, 10, 5, 40, 150), kW, kH));     // cut: not judged
}

TEST(PerceptionSanity, MoreRedThanOrange) {
  // A sparse orange fringe (12 of its 36 box pixels) on a dense red uniform
  // (200 of 256): ~28 red pixels in the orange box, at most 24 not orange.
  const Blob fringe = box(ColourClass::kOrange, 40, 30, 45, 35, 12);
  const Blob uniform = box(ColourClass::kRobotRed, 35, 25, 50, 40, 200);
  EXPECT_TRUE(more_red_than_orange({fringe, uniform}, 0));
  EXPECT_FALSE(more_red_than_orange({fringe, box(ColourClass::kRobotRed, 35, 25, 50, 40, 20)}, 0));  // sparse red
  EXPECT_FALSE(more_red_than_orange({fringe, box(ColourClass::kRobotRed, 60, 25, 70, 40, 150)}, 0));  // elsewhere
  // Only the part of a red blob inside the orange box counts: the uniform
  // overlapping the fringe's box by one column (6 of its 256 box pixels).
  EXPECT_FALSE(more_red_than_orange({fringe, box(ColourClass::kRobotRed, 45, 20, 60, 35, 256)}, 0));
  // Red blobs add up: each covers half the fringe's box (~11 red pixels in
  // it, fewer than the 12 orange); the two together ~22.
  const Blob left = box(ColourClass::kRobotRed, 40, 30, 42, 40, 20);
  const Blob right = box(ColourClass::kRobotRed, 43, 30, 45, 40, 20);
  EXPECT_FALSE(more_red_than_orange({fringe, left}, 0));
  EXPECT_TRUE(more_red_than_orange({fringe, left, right}, 0));
}

TEST(PerceptionSanity, WholeBallInFrontOfARedRobotIsNotRed) {
  // A whole ball fills ~79 % of its box, so at most ~21 % can be red, however
  // dense the uniform behind it: the ball is seen, as in front of a blue robot.
  const Blob ball = box(ColourClass::kOrange, 40, 30, 45, 35, 28);
  EXPECT_FALSE(more_red_than_orange({ball, box(ColourClass::kRobotRed, 30, 20, 60, 50, 900)}, 0));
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
  EXPECT_TRUE(perceive({goal, carpet}, head, m.model, m.field, testing::committed_robot_distance()).blue_goal.seen);
  EXPECT_FALSE(perceive({goal}, head, m.model, m.field, testing::committed_robot_distance()).blue_goal.seen);
  const Blob thin = box(ColourClass::kBlue, 40, 10, 44, 36, 130);
  EXPECT_FALSE(perceive({thin, carpet}, head, m.model, m.field, testing::committed_robot_distance()).blue_goal.seen);
}

TEST(PerceptionSanity, RedOrangeAndOffCarpetOrangeByTheYellowGoalAreNoBall) {
  const Models m;
  JointAngles head;
  const Blob ball = box(ColourClass::kOrange, 40, 40, 45, 45, 28);
  const Blob carpet = box(ColourClass::kFieldGreen, 0, 30, 87, 59, 2000);
  ASSERT_TRUE(perceive({ball, carpet}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
  // A sparse orange fringe on a dense red uniform is no ball; the whole
  // ball in front of the same uniform is.
  const Blob fringe = box(ColourClass::kOrange, 40, 40, 45, 45, 12);
  ASSERT_TRUE(perceive({fringe, carpet}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
  const Blob uniform = box(ColourClass::kRobotRed, 36, 36, 50, 50, 200);
  EXPECT_FALSE(perceive({fringe, carpet, uniform}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
  EXPECT_TRUE(perceive({ball, carpet, uniform}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
  // Beside the yellow goal: with the carpet under it still a ball, without not.
  const Blob yellow = box(ColourClass::kYellow, 46, 34, 80, 44, 300);
  EXPECT_TRUE(perceive({ball, carpet, yellow}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
  EXPECT_FALSE(perceive({ball, yellow}, head, m.model, m.field, testing::committed_robot_distance()).ball.seen);
}

}  // namespace
}  // namespace legged::robot
