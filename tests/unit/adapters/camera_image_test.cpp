// Image camera mode end to end, without the wire: worldsim's
// SensorFrameRenderer fills a robot's SensorFrame with its YUV image, the
// robot's adapter turns it into RobotInputs (refusing malformed images), and
// the brain classifies it with the default colour table, forms blobs and
// perceives; the in-process bridge (launch/sim) does the same for tools.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/config/config_paths.h"
#include "robot/core/team_config.h"
#include "launch/sim/brain_world_bridge.h"
#include "robot/app/robot_msg.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/perceive.h"
#include "robot/vision/default_colour_table.h"
#include "robot/vision/frame_vision.h"
#include "tests/unit/robot/committed_robot_distance.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/camera/world_scene.h"

namespace legged {
namespace {

struct Models {
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
  RobotModel robot = *RobotModel::load(config_dir() + "/robot.yaml");
};

// Robot red-1 (wire 0) at (-1, 0) facing +x, the ball 0.6 m ahead of it.
std::unique_ptr<worldsim::World> ball_ahead_world(const Models& s) {
  worldsim::WorldDef def{s.field, s.robot, worldsim::PhysicsDef(), 7};
  def.physics.legs_move_bodies = false;
  auto world = std::make_unique<worldsim::World>(def);
  world->place_robot(0, Pose2D{-1.0, 0.0, 0.0});
  world->place_ball(Vec2{-0.4, 0.0});
  return world;
}

std::shared_ptr<const robot::vision::ColourTable> default_table() {
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  EXPECT_TRUE(table.ok()) << table.status().message();
  return table.ok() ? *table : nullptr;
}

const Blob* largest(const BlobList& blobs, ColourClass c) {
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (b.colour == c && (!best || b.pixel_count > best->pixel_count)) best = &b;
  }
  return best;
}

TEST(CameraImage, ModeNamesParse) {
  EXPECT_EQ(worldsim::parse_camera_mode("image"), worldsim::CameraMode::kImage);
  EXPECT_EQ(worldsim::parse_camera_mode("blobs"), worldsim::CameraMode::kBlobs);
  EXPECT_FALSE(worldsim::parse_camera_mode("Image").has_value());
  EXPECT_FALSE(worldsim::parse_camera_mode("").has_value());
}

TEST(CameraImage, WorldFillsTheImageDeterministicallyAndTheRobotReadsIt) {
  const Models s;
  auto world = ball_ahead_world(s);
  const worldsim::Scene scene = worldsim::scene_of(*world);
  worldsim::SensorFrameRenderer a(*world, worldsim::CameraMode::kImage), b(*world, worldsim::CameraMode::kImage);
  msg::SensorFrame fa, fb;
  a.fill(scene, 0, 3, &fa);
  b.fill(scene, 0, 3, &fb);
  EXPECT_EQ(fa.camera().mode(), msg::CAMERA_MODE_IMAGE);
  EXPECT_EQ(fa.camera().width_px(), s.robot.camera.width_px);
  EXPECT_EQ(fa.camera().height_px(), s.robot.camera.height_px);
  ASSERT_EQ(fa.camera().yuv().size(), static_cast<size_t>(s.robot.camera.width_px * s.robot.camera.height_px * 3));
  EXPECT_TRUE(fa.camera().blobs().empty());
  EXPECT_EQ(fa.camera().yuv(), fb.camera().yuv());
  EXPECT_EQ(fa.game_revision(), 3u);

  robot::RobotInputs in;
  std::string why;
  ASSERT_TRUE(robot::from_sensor_frame(fa, &in, &why)) << why;
  EXPECT_EQ(in.image.width_px, s.robot.camera.width_px);
  EXPECT_EQ(in.image.height_px, s.robot.camera.height_px);
  EXPECT_EQ(in.image.yuv.size(), fa.camera().yuv().size());
  EXPECT_TRUE(in.blobs.empty());

  // The blob mode of the same renderer class sends blobs and no image.
  worldsim::SensorFrameRenderer blobs(*world, worldsim::CameraMode::kBlobs);
  msg::SensorFrame fc;
  blobs.fill(scene, 0, 3, &fc);
  EXPECT_EQ(fc.camera().mode(), msg::CAMERA_MODE_BLOBS);
  EXPECT_TRUE(fc.camera().yuv().empty());
  EXPECT_FALSE(fc.camera().blobs().empty());
  ASSERT_TRUE(robot::from_sensor_frame(fc, &in, &why)) << why;
  EXPECT_TRUE(in.image.empty());
  EXPECT_FALSE(in.blobs.empty());
}

TEST(CameraImage, MalformedImagesAreRefusedWithAReason) {
  const Models s;
  auto world = ball_ahead_world(s);
  worldsim::SensorFrameRenderer r(*world, worldsim::CameraMode::kImage);
  msg::SensorFrame good;
  r.fill(worldsim::scene_of(*world), 0, 0, &good);
  robot::RobotInputs in;
  std::string why;

  msg::SensorFrame f = good;
  f.camera().yuv().pop_back();  // one byte short
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));
  EXPECT_NE(why.find("YUV bytes"), std::string::npos) << why;

  f = good;
  f.camera().width_px(44);  // size and bytes disagree
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));

  f = good;
  f.camera().width_px(0);
  f.camera().yuv().clear();
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));
  EXPECT_NE(why.find("outside"), std::string::npos) << why;

  f = good;
  f.camera().width_px(200);
  f.camera().height_px(10);
  f.camera().yuv().assign(200 * 10 * 3, 0);
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));

  f = good;
  f.camera().mode(static_cast<msg::CameraMode>(7));
  EXPECT_FALSE(robot::from_sensor_frame(f, &in, &why));
  EXPECT_NE(why.find("camera mode"), std::string::npos) << why;
}

// The robot's vision on the world's image finds the ball where the blob
// camera puts it, and perception measures it at about the same distance.
TEST(CameraImage, VisionOnTheImageSeesTheBallLikeTheBlobCamera) {
  const Models s;
  auto world = ball_ahead_world(s);
  const worldsim::Scene scene = worldsim::scene_of(*world);
  auto table = default_table();
  ASSERT_TRUE(table);

  const sim::SimCamera image_camera(s.field, s.robot, worldsim::CameraMode::kImage);
  const sim::SimCamera blob_camera(s.field, s.robot, worldsim::CameraMode::kBlobs);
  const robot::RobotInputs image_in = sim::robot_inputs(*world, image_camera, scene, 0, GameState{});
  const robot::RobotInputs blob_in = sim::robot_inputs(*world, blob_camera, scene, 0, GameState{});
  ASSERT_FALSE(image_in.image.empty());
  EXPECT_TRUE(image_in.blobs.empty());
  ASSERT_TRUE(blob_in.image.empty());

  robot::vision::FrameVision vision(table);
  const BlobList formed = vision.process(
      robot::vision::YuvImageView{image_in.image.yuv.data(), image_in.image.width_px, image_in.image.height_px});
  const Blob* seen = largest(formed, ColourClass::kOrange);
  const Blob* truth = largest(blob_in.blobs, ColourClass::kOrange);
  ASSERT_NE(truth, nullptr);
  ASSERT_NE(seen, nullptr);
  EXPECT_NEAR(seen->centroid_x_px, truth->centroid_x_px, 1.0);
  EXPECT_NEAR(seen->centroid_y_px, truth->centroid_y_px, 1.0);
  EXPECT_NEAR(static_cast<double>(seen->pixel_count), truth->pixel_count, 0.15 * truth->pixel_count);

  const robot::Percepts from_image = robot::perceive(formed, image_in.joints, s.robot, s.field, robot::testing::committed_robot_distance());
  const robot::Percepts from_blobs = robot::perceive(blob_in.blobs, blob_in.joints, s.robot, s.field, robot::testing::committed_robot_distance());
  ASSERT_TRUE(from_blobs.ball.seen);
  ASSERT_TRUE(from_image.ball.seen);
  EXPECT_NEAR(from_image.ball.distance_m, from_blobs.ball.distance_m, 0.1 * from_blobs.ball.distance_m);
}

TEST(CameraImage, BrainFormsBlobsFromTheImageOnlyWithATable) {
  const Models s;
  auto world = ball_ahead_world(s);
  const sim::SimCamera camera(s.field, s.robot, worldsim::CameraMode::kImage);
  const robot::RobotInputs in = sim::robot_inputs(*world, camera, worldsim::scene_of(*world), 0, GameState{});
  const TeamConfig team;
  robot::RobotBrain brain(RobotId{TeamColour::kRed, 1}, team, s.robot, s.field, robot::testing::committed_robot_distance(), 1);

  EXPECT_TRUE(brain.step(in).trace.blobs.empty()) << "no table: the image is not looked at";
  EXPECT_EQ(brain.last_labels().data, nullptr);

  brain.set_colour_table(default_table());
  const robot::RobotOutputs out = brain.step(in);
  ASSERT_NE(brain.last_labels().data, nullptr);
  EXPECT_EQ(brain.last_labels().width, in.image.width_px);
  EXPECT_NE(largest(out.trace.blobs, ColourClass::kOrange), nullptr);
  EXPECT_NE(largest(out.trace.blobs, ColourClass::kFieldGreen), nullptr);
}

}  // namespace
}  // namespace legged
