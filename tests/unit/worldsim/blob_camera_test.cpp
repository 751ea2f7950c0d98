// Behaviour of the fast blob camera: pinhole size and position, beacon band
// order, occlusion, head panning, nothing from behind the camera,
// determinism.
#include "worldsim/camera/blob_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace legged::worldsim {
namespace {

class BlobCameraTest : public ::testing::Test {
 protected:
  BlobCameraTest() : camera_(field_, model_), pinhole_(model_.camera) {
    for (int i = 0; i < kMaxRobots; ++i) {
      scene_.robots[i].id = *RobotId::from_wire(static_cast<uint32_t>(i));
      scene_.robots[i].on_field = false;
    }
    scene_.robots[0].on_field = true;
    scene_.ball_m = {-1.3, -0.9};  // out of the way by default
  }

  SceneRobot& viewer() { return scene_.robots[0]; }

  std::optional<Blob> find(const BlobList& blobs, ColourClass c) const {
    std::optional<Blob> found;
    for (const Blob& b : blobs) {
      if (b.colour != c) continue;
      EXPECT_FALSE(found.has_value()) << "more than one " << colour_class_name(c) << " blob";
      found = b;
    }
    return found;
  }

  int count(const LabelImage& img, ColourClass c) const {
    int n = 0;
    for (ColourClass l : img.labels) n += l == c;
    return n;
  }

  FieldModel field_;
  RobotModel model_;
  BlobCamera camera_;
  PinholeModel pinhole_;
  Scene scene_;
};

TEST_F(BlobCameraTest, CameraPoseFollowsBodyAndHead) {
  viewer().pose = {0.5, -0.2, kPi / 2};
  const CameraPose p = camera_pose_for(viewer(), model_);
  const double reach = model_.head.neck_forward_m + model_.head.snout_length_m;
  EXPECT_NEAR(p.position_m.x, 0.5, 1e-9);
  EXPECT_NEAR(p.position_m.y, -0.2 + reach, 1e-9);
  EXPECT_NEAR(p.position_m.z, model_.head.neck_height_m, 1e-9);
  const Vec3 optical = p.camera_to_field * Vec3{0, 0, 1};
  EXPECT_NEAR(optical.y, 1.0, 1e-9);
  const Vec3 down = p.camera_to_field * Vec3{0, 1, 0};
  EXPECT_NEAR(down.z, -1.0, 1e-9);
}

TEST_F(BlobCameraTest, BallStraightAheadMatchesPinholePrediction) {
  viewer().pose = {-1.0, 0.0, 0.0};
  const CameraPose cam = camera_pose_for(viewer(), model_);
  const double diameter = field_.def().ball_diameter_m;
  for (double d : {0.4, 0.7, 1.1}) {
    scene_.ball_m = {cam.position_m.x + d, 0.0};
    const BlobList blobs = camera_.render_blobs(scene_, 0);
    const auto ball = find(blobs, ColourClass::kOrange);
    ASSERT_TRUE(ball.has_value()) << "d=" << d;
    const double expected_v = pinhole_.height_px / 2.0 + pinhole_.fy * (cam.position_m.z - diameter / 2) / d;
    EXPECT_NEAR(ball->centroid_x_px, pinhole_.width_px / 2.0, 0.5) << "d=" << d;
    EXPECT_NEAR(ball->centroid_y_px, expected_v, 0.5) << "d=" << d;
    EXPECT_NEAR(ball->width_px(), pinhole_.fx * diameter / d, 1.5) << "d=" << d;
    EXPECT_NEAR(ball->height_px(), pinhole_.fy * diameter / d, 1.5) << "d=" << d;
    const double r_px = pinhole_.fx * diameter / d / 2;
    EXPECT_NEAR(ball->pixel_count, kPi * r_px * r_px * pinhole_.fy / pinhole_.fx, 0.25 * kPi * r_px * r_px);
  }
}

TEST_F(BlobCameraTest, BeaconGivesTwoStackedBandsTopColourAbove) {
  for (int index : {2, 3}) {  // the halfway-line beacons: pink on top on one side, below on the other
    const Beacon& beacon = field_.beacons()[index];
    const double heading = beacon.position_m.y > 0 ? kPi / 2 : -kPi / 2;
    viewer().pose = {0.0, 0.0, heading};
    const BlobList blobs = camera_.render_blobs(scene_, 0);
    const auto top = find(blobs, beacon.top);
    const auto bottom = find(blobs, beacon.bottom);
    ASSERT_TRUE(top.has_value()) << beacon.name;
    ASSERT_TRUE(bottom.has_value()) << beacon.name;
    EXPECT_LT(top->centroid_y_px, bottom->centroid_y_px);
    EXPECT_EQ(top->y_max_px + 1, bottom->y_min_px);  // stacked with no gap
    EXPECT_NEAR(top->centroid_x_px, pinhole_.width_px / 2.0, 0.6);
    EXPECT_NEAR(bottom->centroid_x_px, pinhole_.width_px / 2.0, 0.6);
    EXPECT_NEAR(top->width_px(), bottom->width_px(), 1);
  }
}

TEST_F(BlobCameraTest, LookingAtYellowGoalSeesYellowNotBlue) {
  viewer().pose = {0.3, 0.0, 0.0};
  const BlobList blobs = camera_.render_blobs(scene_, 0);
  const auto yellow = find(blobs, ColourClass::kYellow);
  ASSERT_TRUE(yellow.has_value());
  EXPECT_NEAR(yellow->centroid_x_px, pinhole_.width_px / 2.0, 1.0);
  EXPECT_FALSE(find(blobs, ColourClass::kBlue).has_value());
  EXPECT_TRUE(find(blobs, ColourClass::kFieldGreen).has_value());
  EXPECT_TRUE(find(blobs, ColourClass::kWhite).has_value());
}

TEST_F(BlobCameraTest, LookingDownFillsImageWithCarpet) {
  viewer().pose = {0.0, 0.0, 0.0};
  viewer().head_tilt_rad = -0.8;
  const LabelImage img = camera_.render_labels(scene_, 0);
  EXPECT_EQ(count(img, ColourClass::kFieldGreen), img.width * img.height);
}

TEST_F(BlobCameraTest, RobotBetweenCameraAndBallHidesIt) {
  viewer().pose = {-1.0, 0.0, 0.0};
  scene_.ball_m = {0.0, 0.0};
  const int visible = count(camera_.render_labels(scene_, 0), ColourClass::kOrange);
  EXPECT_GT(visible, 10);
  SceneRobot& blocker = scene_.robots[3];
  blocker.on_field = true;
  blocker.pose = {-0.5, 0.0, kPi / 2};
  const BlobList blobs = camera_.render_blobs(scene_, 0);
  EXPECT_FALSE(find(blobs, ColourClass::kOrange).has_value());
  const auto uniform = find(blobs, ColourClass::kRobotBlue);
  ASSERT_TRUE(uniform.has_value());
  EXPECT_NEAR(uniform->centroid_x_px, pinhole_.width_px / 2.0, 1.0);
  EXPECT_FALSE(find(blobs, ColourClass::kRobotRed).has_value());  // the viewer's own body is not drawn
}

TEST_F(BlobCameraTest, BallInFrontOfRobotStaysVisible) {
  viewer().pose = {-1.0, 0.0, 0.0};
  scene_.ball_m = {-0.5, 0.0};
  const int alone = count(camera_.render_labels(scene_, 0), ColourClass::kOrange);
  scene_.robots[3].on_field = true;
  scene_.robots[3].pose = {-0.3, 0.0, kPi / 2};
  EXPECT_EQ(count(camera_.render_labels(scene_, 0), ColourClass::kOrange), alone);
}

TEST_F(BlobCameraTest, PanningLeftBringsObjectOnTheLeftIntoView) {
  viewer().pose = {0.0, 0.0, 0.0};
  scene_.ball_m = {0.2, 0.6};
  EXPECT_EQ(count(camera_.render_labels(scene_, 0), ColourClass::kOrange), 0);
  viewer().head_pan_rad = 1.4;
  viewer().head_tilt_rad = -0.15;
  const auto ball = find(camera_.render_blobs(scene_, 0), ColourClass::kOrange);
  ASSERT_TRUE(ball.has_value());
  EXPECT_NEAR(ball->centroid_x_px, pinhole_.width_px / 2.0, 4.0);
  viewer().head_pan_rad = -1.4;  // panning the other way loses it
  EXPECT_EQ(count(camera_.render_labels(scene_, 0), ColourClass::kOrange), 0);
}

TEST_F(BlobCameraTest, ObjectsBehindCameraNeverRender) {
  viewer().pose = {0.5, 0.0, 0.0};
  const CameraPose cam = camera_pose_for(viewer(), model_);
  // Directly behind on the optical axis: a projection without the near-plane
  // test would put it in the middle of the image.
  for (double behind : {0.05, 0.3, 0.8}) {
    scene_.ball_m = {cam.position_m.x - behind, 0.0};
    EXPECT_EQ(count(camera_.render_labels(scene_, 0), ColourClass::kOrange), 0) << behind;
  }
  scene_.robots[4].on_field = true;
  scene_.robots[4].pose = {0.1, 0.0, kPi / 2};
  const BlobList blobs = camera_.render_blobs(scene_, 0);
  EXPECT_FALSE(find(blobs, ColourClass::kRobotBlue).has_value());
  EXPECT_FALSE(find(blobs, ColourClass::kBlue).has_value());  // the blue goal is behind too
}

TEST_F(BlobCameraTest, RenderIsDeterministic) {
  viewer().pose = {-1.0, 0.0, 0.1};
  viewer().head_pan_rad = 0.2;
  scene_.ball_m = {0.0, 0.1};
  for (int i = 1; i < kMaxRobots; ++i) {
    scene_.robots[i].on_field = true;
    scene_.robots[i].pose = {0.1 * i, 0.4 * (i - 3), 0.7 * i};
  }
  const BlobCamera other(field_, model_);
  const BlobList a = camera_.render_blobs(scene_, 0);
  const BlobList b = other.render_blobs(scene_, 0);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 3u);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].colour, b[k].colour);
    EXPECT_EQ(a[k].x_min_px, b[k].x_min_px);
    EXPECT_EQ(a[k].y_max_px, b[k].y_max_px);
    EXPECT_EQ(a[k].pixel_count, b[k].pixel_count);
    EXPECT_EQ(a[k].centroid_x_px, b[k].centroid_x_px);
    EXPECT_EQ(a[k].centroid_y_px, b[k].centroid_y_px);
  }
  EXPECT_EQ(camera_.render_labels(scene_, 0).labels, other.render_labels(scene_, 0).labels);
}

TEST_F(BlobCameraTest, BlobStatisticsMatchLabelImage) {
  viewer().pose = {-0.6, 0.2, 0.2};
  scene_.ball_m = {0.0, 0.3};
  const LabelImage img = camera_.render_labels(scene_, 0);
  const auto ball = find(camera_.render_blobs(scene_, 0), ColourClass::kOrange);
  ASSERT_TRUE(ball.has_value());
  int n = 0;
  double sx = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.at(x, y) != ColourClass::kOrange) continue;
      ++n;
      sx += x + 0.5;
      EXPECT_GE(x, ball->x_min_px);
      EXPECT_LE(x, ball->x_max_px);
      EXPECT_GE(y, ball->y_min_px);
      EXPECT_LE(y, ball->y_max_px);
    }
  }
  EXPECT_EQ(static_cast<uint32_t>(n), ball->pixel_count);
  EXPECT_NEAR(sx / n, ball->centroid_x_px, 1e-9);
}

}  // namespace
}  // namespace legged::worldsim
