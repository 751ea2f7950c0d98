// Behaviour of the non-camera sensors: IR range to robots and walls, its
// range limits and pitch cut-off, the chin switch and mouth load.
#include "worldsim/sensors/robot_sensors.h"

#include <gtest/gtest.h>

#include <memory>

#include "common/core/geometry.h"

namespace legged::worldsim {
namespace {

class RobotSensorsTest : public ::testing::Test {
 protected:
  // Legs off: the tests below push the body by the direct walk.
  static WorldDef direct_walk_def() {
    WorldDef def;
    def.physics.legs_move_bodies = false;
    return def;
  }
  RobotSensorsTest() : world_(std::make_unique<World>(direct_walk_def())) {
    for (int i = 1; i < kMaxRobots; ++i) world_->set_active(i, false);
    world_->place_ball({-1.2, -0.8});
  }

  void tilt_head(double tilt_rad, double pan_rad = 0.0) {
    std::array<RobotCommand, kMaxRobots> c;
    c[0].present = true;
    c[0].head_tilt_rad = tilt_rad;
    c[0].head_pan_rad = pan_rad;
    for (int t = 0; t < 25; ++t) world_->step(c);
  }

  double camera_forward_m() const {
    return world_->def().robot.head.neck_forward_m + world_->def().robot.head.snout_length_m;
  }

  std::unique_ptr<World> world_;
};

TEST_F(RobotSensorsTest, IrMeasuresDistanceToRobotAhead) {
  world_->place_robot(0, {0.0, 0.0, 0.0});
  world_->set_active(3, true);
  world_->place_robot(3, {0.6, 0.0, kPi / 2});  // broadside: near face at x = 0.6 - width/2
  const double face = 0.6 - world_->def().robot.body.width_m / 2;
  EXPECT_NEAR(read_sensors(*world_, 0).ir_range_m, face - camera_forward_m(), 1e-4);
}

// Seed 4.3.1: below 10 cm the IR reads between 10 and 20 cm, never
// "nothing": a robot in contact ahead is still seen (folded: 2 min - d).
TEST_F(RobotSensorsTest, IrBelowMinRangeReadsFoldedBackNotNothing) {
  const IrDef& ir = world_->def().robot.ir;
  world_->set_active(3, true);
  for (const double gap_m : {0.01, 0.04, 0.08}) {
    world_->place_robot(0, {0.0, 0.0, 0.0});
    const double face = camera_forward_m() + gap_m;  // the near face this far ahead of the camera
    world_->place_robot(3, {face + world_->def().robot.body.width_m / 2, 0.0, kPi / 2});
    const double reading = read_sensors(*world_, 0).ir_range_m;
    EXPECT_NEAR(reading, 2 * ir.min_range_m - gap_m, 1e-4) << "gap " << gap_m;
    EXPECT_GE(reading, ir.min_range_m);
    EXPECT_LE(reading, 2 * ir.min_range_m);
  }
}

TEST_F(RobotSensorsTest, IrMeasuresDistanceToWall) {
  world_->place_robot(0, {1.0, 0.5, 0.0});
  const double wall_x = world_->def().field.half_length_m();
  EXPECT_NEAR(read_sensors(*world_, 0).ir_range_m, wall_x - 1.0 - camera_forward_m(), 1e-4);
}

TEST_F(RobotSensorsTest, IrFollowsHeadPan) {
  world_->place_robot(0, {0.0, 0.6, 0.0});
  tilt_head(0.0, kPi / 2);  // looking left at the +y wall
  const double pan = world_->robot(0).head_pan_rad;
  ASSERT_NEAR(pan, kPi / 2, 1e-9);
  const double expected = world_->def().field.half_width_m() - 0.6 - world_->def().robot.head.snout_length_m;
  EXPECT_NEAR(read_sensors(*world_, 0).ir_range_m, expected, 1e-4);
}

TEST_F(RobotSensorsTest, IrBeyondMaxRangeReadsNoTarget) {
  world_->place_robot(0, {-0.5, 0.0, 0.0});
  EXPECT_EQ(read_sensors(*world_, 0).ir_range_m, world_->def().robot.ir.no_target_m);
}

TEST_F(RobotSensorsTest, IrPointingDownReadsNoTarget) {
  world_->place_robot(0, {1.0, 0.5, 0.0});
  tilt_head(-0.5);
  EXPECT_EQ(read_sensors(*world_, 0).ir_range_m, world_->def().robot.ir.no_target_m);
  tilt_head(-0.1);  // above the cut-off the wall is seen again
  EXPECT_LT(read_sensors(*world_, 0).ir_range_m, world_->def().robot.ir.max_range_m);
}

TEST_F(RobotSensorsTest, ChinSwitchOnlyWhenBallTouchesFront) {
  world_->place_robot(0, {0.0, 0.0, 0.0});
  const double front = world_->def().robot.body.length_m / 2;
  const double r = world_->def().field.def().ball_diameter_m / 2;
  world_->place_ball({front + r + 0.01, 0.0});
  SensorReadings s = read_sensors(*world_, 0);
  EXPECT_TRUE(s.chin_switch);
  EXPECT_NEAR(s.mouth_load, 1.0, 1e-6);
  world_->place_ball({front + r + 0.05, 0.0});
  s = read_sensors(*world_, 0);
  EXPECT_FALSE(s.chin_switch);
  EXPECT_GT(s.mouth_load, 0.0);
  EXPECT_LT(s.mouth_load, 0.6);
  world_->place_ball({front + r + 0.01, 0.1});  // beside the chin
  EXPECT_FALSE(read_sensors(*world_, 0).chin_switch);
  world_->place_ball({-front - r - 0.01, 0.0});  // touching the rear
  s = read_sensors(*world_, 0);
  EXPECT_FALSE(s.chin_switch);
  EXPECT_EQ(s.mouth_load, 0.0);
}

TEST_F(RobotSensorsTest, BallPushedByRobotPressesChin) {
  world_->place_robot(0, {0.0, 0.0, 0.0});
  world_->place_ball({0.3, 0.0});
  std::array<RobotCommand, kMaxRobots> c;
  c[0].present = true;
  c[0].forward_mps = 0.05;
  // 0.3 m ahead: about 65 ticks until contact, then the ball is pushed along.
  for (int t = 0; t < 60; ++t) {
    world_->step(c);
    ASSERT_FALSE(read_sensors(*world_, 0).chin_switch) << "tick " << t;
  }
  for (int t = 0; t < 10; ++t) world_->step(c);
  for (int t = 0; t < 30; ++t) {
    world_->step(c);
    const SensorReadings s = read_sensors(*world_, 0);
    EXPECT_TRUE(s.chin_switch) << "tick " << t;
    EXPECT_GT(s.mouth_load, 0.9);
  }
  EXPECT_GT(world_->ball().position_m.x, 0.32);  // it moved with the robot
}

TEST_F(RobotSensorsTest, JointReadingsAreActualHeadAngles) {
  tilt_head(-0.3, 0.4);
  const SensorReadings s = read_sensors(*world_, 0);
  EXPECT_EQ(s.head_tilt_rad, world_->robot(0).head_tilt_rad);
  EXPECT_NEAR(s.head_tilt_rad, -0.3, 1e-9);
  EXPECT_NEAR(s.head_pan_rad, 0.4, 1e-9);
}

// The leg readings are what the speed-limited motors reached: a jump of
// the commanded knees shows up spread over frames, not at once.
TEST(RobotSensorsLegs, LegReadingsAreTheReachedNotTheCommandedAngles) {
  for (bool legs_on : {true, false}) {
    WorldDef def;
    def.physics.legs_move_bodies = legs_on;
    def.physics.leg_joint_max_speed_dps = 100.0;  // 0.8 deg per 8 ms frame
    World world(def);
    std::array<RobotCommand, kMaxRobots> c{};
    c[0].present = true;
    c[0].has_leg_frames = true;
    std::array<double, 12> stance{};
    for (int leg = 0; leg < 4; ++leg) stance[3 * leg + 2] = 1.0;  // knees bent
    for (auto& f : c[0].leg_frames) f = stance;
    world.step(c);  // the first frame takes the pose at once
    EXPECT_EQ(read_sensors(world, 0).leg_rad, stance) << "legs " << legs_on;
    std::array<double, 12> target = stance;
    target[2] = 1.5;  // FL knee +0.5 rad
    for (auto& f : c[0].leg_frames) f = target;
    world.step(c);  // 5 frames: at most 5 x 0.8 deg = 4 deg = 0.0698 rad
    const SensorReadings s = read_sensors(world, 0);
    EXPECT_NEAR(s.leg_rad[2], 1.0 + deg_to_rad(4.0), 1e-9) << "legs " << legs_on;
    EXPECT_EQ(s.leg_rad[5], 1.0);
  }
}

}  // namespace
}  // namespace legged::worldsim
