// Recognition on images the world's image camera renders, classified with
// the build's default colour table: robots at known distances (the fitted
// distance curve end to end), and a head roll carried through the
// camera-to-neck transform.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/config/config_paths.h"
#include "robot/perception/perceive.h"
#include "robot/vision/default_colour_table.h"
#include "robot/vision/frame_vision.h"
#include "tests/unit/robot/committed_robot_distance.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/camera/scene_geometry.h"

namespace legged {
namespace {

struct Rig {
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
  RobotModel model = *RobotModel::load(config_dir() + "/robot.yaml");
  worldsim::ImageCamera camera{field, model};
  robot::vision::FrameVision vision{*robot::vision::load_colour_table(robot::vision::default_colour_table_path())};

  // Viewer wire 0 at the origin facing +x; every other robot off the field.
  worldsim::Scene scene() const {
    worldsim::Scene s;
    for (int i = 0; i < kMaxRobots; ++i) {
      s.robots[i].id = *RobotId::from_wire(static_cast<uint32_t>(i));
      s.robots[i].on_field = i == 0;
      s.robots[i].pose = {0.0, 0.0, 0.0};
    }
    s.ball_m = {-1.4, 0.9};  // behind the viewer
    return s;
  }

  robot::Percepts perceive(const worldsim::Scene& s, double ir_range_m, double assumed_roll_rad) {
    const worldsim::YuvFrame f = camera.render(s, 0, 11, 0, 0.0);
    const BlobList& blobs = vision.process(robot::vision::YuvImageView{f.yuv.data(), f.width, f.height});
    robot::JointAngles head;
    head.head_tilt_rad = s.robots[0].head_tilt_rad;
    head.head_pan_rad = s.robots[0].head_pan_rad;
    head.head_roll_rad = assumed_roll_rad;
    return robot::perceive(blobs, head, ir_range_m, model, field, robot::testing::committed_robot_distance());
  }
};

const robot::RobotPercept* of_team(const robot::Percepts& p, TeamColour t) {
  for (const auto& r : p.robots) {
    if (r.team == t) return &r;
  }
  return nullptr;
}

// Horizontal distance from the viewer's camera to the nearest body point.
double true_distance(const Rig& rig, const worldsim::Scene& s, int wire) {
  const Vec3 cam = worldsim::camera_pose_for(s.robots[0], rig.model).position_m;
  return worldsim::robot_depth_m(rig.model.body, s.robots[wire].pose, cam);
}

TEST(RobotRecognitionImage, FittedCurveMeasuresRenderedRobots) {
  Rig rig;
  int checked = 0;
  for (double centre_m : {0.30, 0.40, 0.50}) {
    for (double heading : {0.0, kPi / 2, kPi / 4}) {
      for (int wire : {1, 4}) {  // red-2, blue-2
        worldsim::Scene s = rig.scene();
        s.robots[0].head_tilt_rad = -0.2;
        s.robots[wire].on_field = true;
        s.robots[wire].pose = {0.16 + centre_m, 0.05, heading};
        const TeamColour team = s.robots[wire].id.team;
        const double truth = true_distance(rig, s, wire);
        const robot::Percepts p = rig.perceive(s, rig.model.ir.no_target_m, 0.0);
        const robot::RobotPercept* r = of_team(p, team);
        if (truth > 0.6) continue;  // beyond the seed's range
        ASSERT_NE(r, nullptr) << "centre " << centre_m << " heading " << heading << " wire " << wire;
        ++checked;
        EXPECT_NEAR(r->camera_distance_m, truth, 0.35 * truth) << "centre " << centre_m << " heading " << heading;
        const double true_bearing = std::atan2(0.05, 0.16 + centre_m - rig.model.head.neck_forward_m);
        EXPECT_NEAR(r->object.bearing_rad, true_bearing, 0.08);
        EXPECT_EQ(of_team(p, team == TeamColour::kRed ? TeamColour::kBlue : TeamColour::kRed), nullptr);
      }
    }
  }
  EXPECT_GE(checked, 12);
}

TEST(RobotRecognitionImage, IrStraightAheadReplacesTheCurve) {
  Rig rig;
  worldsim::Scene s = rig.scene();
  s.robots[0].head_tilt_rad = -0.3;
  s.robots[1].on_field = true;
  s.robots[1].pose = {0.16 + 0.25, 0.0, kPi / 2};
  const double truth = true_distance(rig, s, 1);
  const robot::Percepts p = rig.perceive(s, truth, 0.0);
  const robot::RobotPercept* r = of_team(p, TeamColour::kRed);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->from_ir);
  EXPECT_DOUBLE_EQ(r->camera_distance_m, truth);
}

// The same scene seen with a level head and with the head rolled: told the
// roll, recognition measures the rolled image as it does the level one;
// ignoring the roll misplaces the ball off the image centre.
TEST(RobotRecognitionImage, HeadRollIsInTheCameraToNeckTransform) {
  Rig rig;
  worldsim::Scene s = rig.scene();
  s.robots[0].head_tilt_rad = -0.15;
  s.ball_m = {0.5, -0.15};
  s.robots[3].on_field = true;  // blue-1, its back to the viewer
  s.robots[3].pose = {0.65, 0.05, 0.0};
  const robot::Percepts level = rig.perceive(s, rig.model.ir.no_target_m, 0.0);
  ASSERT_TRUE(level.ball.seen);
  const robot::RobotPercept* robot_level = of_team(level, TeamColour::kBlue);
  ASSERT_NE(robot_level, nullptr);

  for (double roll : {0.25, -0.25}) {
    s.robots[0].head_roll_rad = roll;
    const robot::Percepts told = rig.perceive(s, rig.model.ir.no_target_m, roll);
    const robot::Percepts ignored = rig.perceive(s, rig.model.ir.no_target_m, 0.0);
    ASSERT_TRUE(told.ball.seen) << roll;
    ASSERT_TRUE(ignored.ball.seen) << roll;
    // Off the image centre, a roll moves the ball's image mostly up or down.
    EXPECT_LT((told.ball.position_m - level.ball.position_m).norm(), 0.03) << roll;
    EXPECT_NEAR(told.ball.elevation_rad, level.ball.elevation_rad, 0.01) << roll;
    EXPECT_NEAR(told.ball.bearing_rad, level.ball.bearing_rad, 0.01) << roll;
    EXPECT_GT(std::abs(ignored.ball.elevation_rad - level.ball.elevation_rad), 0.05) << roll;

    const robot::RobotPercept* r = of_team(told, TeamColour::kBlue);
    ASSERT_NE(r, nullptr) << roll;
    EXPECT_NEAR(r->camera_distance_m, robot_level->camera_distance_m, 0.15 * robot_level->camera_distance_m);
    EXPECT_NEAR(r->object.bearing_rad, robot_level->object.bearing_rad, 0.04) << roll;
  }
  // And the level view is right about the robot.
  const double truth = true_distance(rig, s, 3);
  EXPECT_NEAR(robot_level->camera_distance_m, truth, 0.35 * truth);
}

}  // namespace
}  // namespace legged
