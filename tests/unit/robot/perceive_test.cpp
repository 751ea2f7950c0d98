// Object recognition on blobs rendered through the shared camera model.
#include "robot/perception/perceive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/core/rng.h"

#include "tests/unit/robot/synthetic_camera.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::robot {
namespace {

using testing::SyntheticCamera;

struct Scene {
  RobotModel model;
  FieldModel field;
};

// Head angles that point the camera roughly at a body-frame point, plus an
// offset so the object sits off the image centre.
JointAngles aim_at(const RobotModel& m, const Vec3& p, double tilt_offset, double pan_offset) {
  JointAngles j;
  const double dx = p.x - m.head.neck_forward_m, dz = p.z - m.head.neck_height_m;
  j.head_pan_rad = std::atan2(p.y, dx) + pan_offset;
  j.head_tilt_rad = std::clamp(std::atan2(dz, std::hypot(dx, p.y)) + tilt_offset, m.head.tilt_min_rad,
                               m.head.tilt_max_rad);
  return j;
}

// A ball at `range_m` from the neck (ground distance) and `bearing_rad`.
Vec3 ball_at(const Scene& s, double range_m, double bearing_rad) {
  return {s.model.head.neck_forward_m + range_m * std::cos(bearing_rad), range_m * std::sin(bearing_rad),
          s.field.def().ball_diameter_m / 2};
}

// Over seeded random bearings and head offsets (the ball anywhere in the
// image). At 1.5 m the ball is about 4 pixels across and the camera only
// 0.12 m up, so pixel quantisation alone moves single-image estimates by a
// few percent: there most, not all, must be within 5 %.
TEST(RobotPerceive, BallDistanceWithinFivePercentAndBearingWithinTwoDegreesWithHeadTurned) {
  Scene s;
  const double r = s.field.def().ball_diameter_m / 2;
  RngStream rng(2000, 1);
  for (double range : {0.3, 0.8, 1.5}) {
    int within = 0, seen = 0;
    double sum_sq = 0.0;
    constexpr int kTrials = 300;
    for (int i = 0; i < kTrials; ++i) {
      const double bearing = rng.uniform(-1.0, 1.0);
      const Vec3 ball = ball_at(s, range, bearing);
      const JointAngles head = aim_at(s.model, ball, rng.uniform(-0.15, 0.15), rng.uniform(-0.3, 0.3));
      SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
      cam.add_sphere(ball, r, ColourClass::kOrange);
      const Percepts p = perceive(cam.render(), head, s.model, s.field, testing::committed_robot_distance());
      SCOPED_TRACE(::testing::Message() << "range " << range << " bearing " << bearing << " tilt "
                                        << head.head_tilt_rad << " pan " << head.head_pan_rad);
      ASSERT_TRUE(p.ball.seen);
      ++seen;
      const double rel_error = (p.ball.distance_m - range) / range;
      sum_sq += rel_error * rel_error;
      if (std::abs(rel_error) <= 0.05) ++within;
      EXPECT_LT(std::abs(rel_error), 0.10);
      EXPECT_NEAR(p.ball.bearing_rad, bearing, deg_to_rad(2.0));
      EXPECT_LT(p.ball.elevation_rad, 0.0);
      EXPECT_GT(p.ball.confidence, 500.0);
      EXPECT_LE(p.ball.confidence, 1000.0);
    }
    SCOPED_TRACE(::testing::Message() << "range " << range);
    EXPECT_LT(std::sqrt(sum_sq / seen), range < 1.0 ? 0.02 : 0.035);
    if (range < 1.0) {
      EXPECT_EQ(within, kTrials);
    } else {
      EXPECT_GE(within, kTrials * 85 / 100);
    }
  }
}

TEST(RobotPerceive, BallCutByTheImageBottomStillMeasuredFromItsUncutEdge) {
  Scene s;
  const Vec3 ball = ball_at(s, 0.3, 0.1);
  JointAngles head = aim_at(s.model, ball, 0.3, 0.0);  // looking over the ball: its bottom is cut
  SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
  cam.add_sphere(ball, s.field.def().ball_diameter_m / 2, ColourClass::kOrange);
  const BlobList blobs = cam.render();
  ASSERT_EQ(blobs.size(), 1u);
  ASSERT_EQ(blobs[0].y_max_px, s.model.camera.height_px - 1);
  const Percepts p = perceive(blobs, head, s.model, s.field, testing::committed_robot_distance());
  ASSERT_TRUE(p.ball.seen);
  EXPECT_NEAR(p.ball.distance_m, 0.3, 0.05 * 0.3);
  EXPECT_NEAR(p.ball.bearing_rad, 0.1, deg_to_rad(2.0));
}

TEST(RobotPerceive, OrangeBlobHigherThanTwentyDegreesIsNotTheBall) {
  Scene s;
  const double r = s.field.def().ball_diameter_m / 2;
  const Vec3 high{0.70, 0.0, 0.36};  // about 22 degrees above the neck
  JointAngles head;
  head.head_tilt_rad = s.model.head.tilt_max_rad;
  SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
  cam.add_sphere(high, r, ColourClass::kOrange);
  const BlobList blobs = cam.render();
  ASSERT_EQ(blobs.size(), 1u);  // it is in view...
  EXPECT_FALSE(perceive(blobs, head, s.model, s.field, testing::committed_robot_distance()).ball.seen);  // ...but rejected

  // With a real (smaller) ball in the image too, the real one is chosen.
  SyntheticCamera both(s.model, head.head_tilt_rad, head.head_pan_rad);
  both.add_sphere(high, r, ColourClass::kOrange);
  const Vec3 real = ball_at(s, 1.2, -0.2);
  both.add_sphere(real, r, ColourClass::kOrange);
  const BlobList two = both.render();
  ASSERT_EQ(two.size(), 2u);
  ASSERT_GT(two[0].pixel_count, two[1].pixel_count);
  const Percepts p = perceive(two, head, s.model, s.field, testing::committed_robot_distance());
  ASSERT_TRUE(p.ball.seen);
  EXPECT_EQ(p.ball.blob_index, 1);
  EXPECT_NEAR(p.ball.distance_m, 1.2, 0.06);
}

// Hall clutter the table calls orange lies at or above the horizon; a ball
// on the carpet as far as the field reaches, on the same bearing, is seen.
TEST(RobotPerceive, OrangeAtOrAboveTheHorizonIsNotTheBall) {
  Scene s;
  JointAngles head;
  head.head_tilt_rad = s.model.head.tilt_max_rad;
  const double r = s.field.def().ball_diameter_m / 2;
  for (const Vec3& clutter : {Vec3{3.0, 0.25, 0.85}, Vec3{3.0, 0.25, 0.16}, Vec3{6.0, 0.5, 0.10}}) {
    SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
    cam.add_sphere(clutter, 0.06, ColourClass::kOrange);
    EXPECT_FALSE(perceive(cam.render(), head, s.model, s.field, testing::committed_robot_distance()).ball.seen)
        << clutter.x << " " << clutter.y << " " << clutter.z;
  }
  SyntheticCamera far(s.model, head.head_tilt_rad, head.head_pan_rad);
  far.add_sphere({3.2, 0.25, r}, r, ColourClass::kOrange);
  EXPECT_TRUE(perceive(far.render(), head, s.model, s.field, testing::committed_robot_distance()).ball.seen);
}

// The seed's check (4.2.3): the ball must lie lower in the image than every
// beacon seen. A real beacon stands above the horizon, so only a beacon
// drawn lower than it could be (the blobs moved down) catches a ball on
// the carpet.
TEST(RobotPerceive, OrangeBlobAboveABeaconIsNotTheBall) {
  Scene s;
  const FieldDef& def = s.field.def();
  JointAngles head;
  head.head_tilt_rad = 0.0;
  const double r = def.ball_diameter_m / 2;
  SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
  cam.add_sphere({2.5, 0.25, r}, r, ColourClass::kOrange);
  cam.add_beacon({1.0, -0.2}, ColourClass::kPink, ColourClass::kGreen, def);
  BlobList blobs = cam.render();
  const Percepts as_seen = perceive(blobs, head, s.model, s.field, testing::committed_robot_distance());
  ASSERT_EQ(as_seen.beacons.size(), 1u);
  ASSERT_TRUE(as_seen.ball.seen);
  int ball_bottom_px = 0;
  for (const Blob& b : blobs) ball_bottom_px = b.colour == ColourClass::kOrange ? b.y_max_px : ball_bottom_px;
  int beacon_top_px = 1000;
  for (const Blob& b : blobs) {
    if (b.colour == ColourClass::kPink || b.colour == ColourClass::kGreen) beacon_top_px = std::min(beacon_top_px, b.y_min_px);
  }
  const int shift_px = ball_bottom_px - beacon_top_px + 2;
  ASSERT_GT(shift_px, 0);
  for (Blob& b : blobs) {
    if (b.colour != ColourClass::kPink && b.colour != ColourClass::kGreen) continue;
    b.y_min_px += shift_px;
    b.y_max_px += shift_px;
    b.centroid_y_px += shift_px;
  }
  const Percepts p = perceive(blobs, head, s.model, s.field, testing::committed_robot_distance());
  ASSERT_EQ(p.beacons.size(), 1u);
  EXPECT_FALSE(p.ball.seen);
}

TEST(RobotPerceive, PinkOverYellowIsThePinkYellowBeaconAndSwappedIsTheOther) {
  Scene s;
  const FieldDef& def = s.field.def();
  const auto& beacons = s.field.beacons();
  const Vec2 axis{1.2, 0.3};
  JointAngles head;
  head.head_pan_rad = 0.2;
  head.head_tilt_rad = 0.0;
  const double truth_m = std::hypot(axis.x - s.model.head.neck_forward_m, axis.y);
  for (bool pink_top : {true, false}) {
    SyntheticCamera cam(s.model, head.head_tilt_rad, head.head_pan_rad);
    cam.add_beacon(axis, pink_top ? ColourClass::kPink : ColourClass::kYellow,
                   pink_top ? ColourClass::kYellow : ColourClass::kPink, def);
    const Percepts p = perceive(cam.render(), head, s.model, s.field, testing::committed_robot_distance());
    ASSERT_EQ(p.beacons.size(), 1u);
    const Beacon& b = beacons[p.beacons[0].beacon_index];
    EXPECT_EQ(b.top, pink_top ? ColourClass::kPink : ColourClass::kYellow);
    EXPECT_EQ(b.bottom, pink_top ? ColourClass::kYellow : ColourClass::kPink);
    EXPECT_EQ(b.name, pink_top ? "pink-yellow" : "yellow-pink");
    EXPECT_NEAR(p.beacons[0].object.distance_m, truth_m, 0.08 * truth_m);
    EXPECT_NEAR(p.beacons[0].object.bearing_rad, std::atan2(axis.y, axis.x - s.model.head.neck_forward_m),
                deg_to_rad(2.0));
    EXPECT_GT(p.beacons[0].object.confidence, 500.0);
    // The yellow band belongs to the beacon, so it is not taken for a goal.
    EXPECT_FALSE(p.yellow_goal.seen);
  }
}

TEST(RobotPerceive, PinkBandBesideAGoalBlobOfOtherWidthIsNoBeacon) {
  Scene s;
  Blob pink{ColourClass::kPink, 40, 10, 43, 13, 16, 41.5, 11.5};
  Blob goal{ColourClass::kBlue, 20, 14, 70, 38, 1200, 45.0, 26.0};
  Blob carpet{ColourClass::kFieldGreen, 0, 39, 87, 59, 1700, 44.0, 49.0};
  JointAngles head;
  const Percepts p = perceive({pink, goal, carpet}, head, s.model, s.field, testing::committed_robot_distance());
  EXPECT_TRUE(p.beacons.empty());
  EXPECT_TRUE(p.blue_goal.seen);
}

TEST(RobotPerceive, OnlyTheBiggerGoalIsKeptWhenBothColoursAreSeen) {
  Scene s;
  Blob yellow{ColourClass::kYellow, 5, 20, 25, 30, 200, 15.0, 25.0};
  Blob blue{ColourClass::kBlue, 40, 18, 80, 35, 600, 60.0, 26.5};
  Blob carpet{ColourClass::kFieldGreen, 0, 31, 87, 59, 2300, 44.0, 45.0};
  JointAngles head;
  const Percepts p = perceive({yellow, blue, carpet}, head, s.model, s.field, testing::committed_robot_distance());
  EXPECT_TRUE(p.blue_goal.seen);
  EXPECT_FALSE(p.yellow_goal.seen);
  EXPECT_EQ(p.blue_goal.blob_index, 1);
  // Bottom edge below the horizon: the goal is in front at a finite range.
  EXPECT_GT(p.blue_goal.distance_m, 0.1);
  EXPECT_LT(p.blue_goal.distance_m, 3.0);
}

TEST(RobotPerceive, GoalDistanceFromTheBottomEdgeOnTheGround) {
  Scene s;
  // Build the goal blob's bottom edge from a known ground point 1.0 m ahead.
  const CameraDef& c = s.model.camera;
  const PinholeModel pin(c);
  const HeadCameraPose pose = head_camera_pose(s.model.head, 0.0, 0.0);
  const Vec3 ground{1.0 + s.model.head.neck_forward_m, 0.0, 0.0};
  const Vec3 in_cam = pose.camera_to_body.transposed() * (ground - pose.position_m);
  const int bottom_row = static_cast<int>(std::lround(pin.v(in_cam))) - 1;  // y_max + 1 = edge
  Blob yellow{ColourClass::kYellow, 30, bottom_row - 12, 58, bottom_row, 300, 44.0, bottom_row - 6.0};
  Blob carpet{ColourClass::kFieldGreen, 0, bottom_row + 1, 87, 59, 1000, 44.0, 55.0};
  JointAngles head;
  const Percepts p = perceive({yellow, carpet}, head, s.model, s.field, testing::committed_robot_distance());
  ASSERT_TRUE(p.yellow_goal.seen);
  EXPECT_NEAR(p.yellow_goal.distance_m, 1.0, 0.1);
  EXPECT_NEAR(p.yellow_goal.bearing_rad, 0.0, deg_to_rad(2.0));
}

}  // namespace
}  // namespace legged::robot
