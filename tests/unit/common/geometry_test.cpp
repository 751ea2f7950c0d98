#include "common/core/geometry.h"

#include <gtest/gtest.h>

#include "common/core/camera_geometry.h"
#include "common/core/robot_id.h"

namespace legged {
namespace {

TEST(Geometry, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalize_angle_rad(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle_rad(-kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle_rad(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(normalize_angle_rad(0.25), 0.25, 1e-12);
}

TEST(Geometry, PoseRelativeAndParentAreInverse) {
  const Pose2D p{1.0, -0.5, 0.7};
  const Vec2 world{0.3, 0.8};
  const Vec2 back = p.to_parent(p.to_relative(world));
  EXPECT_NEAR(back.x, world.x, 1e-12);
  EXPECT_NEAR(back.y, world.y, 1e-12);
  // A point straight ahead of a robot facing +y lies at +y.
  const Vec2 ahead = Pose2D{0, 0, kPi / 2}.to_parent({1, 0});
  EXPECT_NEAR(ahead.x, 0, 1e-12);
  EXPECT_NEAR(ahead.y, 1, 1e-12);
}

TEST(Geometry, OdometryMovesInTheRobotFrame) {
  const Pose2D p = Pose2D{0, 0, kPi / 2}.moved_by(0.1, 0.0, 0.2);
  EXPECT_NEAR(p.x_m, 0, 1e-12);
  EXPECT_NEAR(p.y_m, 0.1, 1e-12);
  EXPECT_NEAR(p.heading_rad, kPi / 2 + 0.2, 1e-12);
}

TEST(CameraGeometry, LevelHeadLooksForwardAndProjectsTheCentre) {
  HeadDef head;
  const HeadCameraPose cam = head_camera_pose(head, 0.0, 0.0);
  EXPECT_NEAR(cam.position_m.x, head.neck_forward_m + head.snout_length_m, 1e-12);
  EXPECT_NEAR(cam.position_m.z, head.neck_height_m, 1e-12);
  // Camera z axis (third column) is body +x; camera x (first column) is body -y (right).
  const Vec3 z = cam.camera_to_body * Vec3{0, 0, 1};
  const Vec3 x = cam.camera_to_body * Vec3{1, 0, 0};
  EXPECT_NEAR(z.x, 1, 1e-12);
  EXPECT_NEAR(x.y, -1, 1e-12);
  PinholeModel pin(CameraDef{});
  EXPECT_NEAR(pin.u({0, 0, 1}), 44.0, 1e-12);
  EXPECT_NEAR(pin.v({0, 0, 1}), 30.0, 1e-12);
  // A point to the right of the axis lands right of centre.
  EXPECT_GT(pin.u({0.1, 0, 1}), 44.0);
}

TEST(CameraGeometry, PanLeftAndTiltDownTurnTheOpticalAxis) {
  HeadDef head;
  const Vec3 z_left = head_camera_pose(head, 0.0, 0.5).camera_to_body * Vec3{0, 0, 1};
  EXPECT_GT(z_left.y, 0.4);
  const Vec3 z_down = head_camera_pose(head, -0.5, 0.0).camera_to_body * Vec3{0, 0, 1};
  EXPECT_LT(z_down.z, -0.4);
}

TEST(RobotId, WireIdsRoundTrip) {
  for (uint32_t w = 0; w < 6; ++w) {
    auto id = RobotId::from_wire(w);
    ASSERT_TRUE(id);
    EXPECT_EQ(id->wire(), w);
  }
  EXPECT_FALSE(RobotId::from_wire(6));
  EXPECT_EQ(RobotId::from_wire(4)->name(), "blue-2");
}

}  // namespace
}  // namespace legged
