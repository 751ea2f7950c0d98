// The image camera's only state that advances with a rendered frame, the
// motion blur's previous head pan per robot (worldsim/app/sensor_frames.h):
// a renderer that was only advanced without rendering (a world rebuilt from
// its journal) renders the next frame byte for byte like one that rendered
// every frame, and one that was not advanced does not.
#include <gtest/gtest.h>

#include <cmath>

#include "common/config/config_paths.h"
#include "worldsim/app/sensor_frames.h"
#include "worldsim/camera/world_scene.h"

namespace legged::worldsim {
namespace {

TEST(FrameHistory, AdvancingWithoutRenderingLeavesTheBlurHistoryOfRendering) {
  const FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
  const RobotModel robot = *RobotModel::load(config_dir() + "/robot.yaml");
  WorldDef def{field, robot, PhysicsDef(), 3};
  def.physics.legs_move_bodies = false;
  World world(def);
  SensorFrameRenderer rendered(world, CameraMode::kImage), advanced(world, CameraMode::kImage),
      fresh(world, CameraMode::kImage);
  std::array<RobotCommand, kMaxRobots> commands{};
  legged::msg::SensorFrame scratch;
  for (int t = 0; t < 30; ++t) {
    const Scene scene = scene_of(world);
    for (int id = 0; id < kMaxRobots; ++id) rendered.fill(scene, id, 0, &scratch);
    advanced.advance_without_rendering(kMaxRobots);
    for (int id = 0; id < kMaxRobots; ++id) {
      commands[id].present = true;
      commands[id].head_pan_rad = 1.2 * std::sin(0.3 * t + id);  // the head pans fast: blur
      commands[id].head_tilt_rad = -0.3;
    }
    world.step(commands);
  }
  const Scene scene = scene_of(world);
  int differing_from_fresh = 0;
  for (int id = 0; id < kMaxRobots; ++id) {
    legged::msg::SensorFrame a, b, c;
    rendered.fill(scene, id, 0, &a);
    advanced.fill(scene, id, 0, &b);
    fresh.fill(scene, id, 0, &c);
    EXPECT_EQ(a.camera().yuv(), b.camera().yuv()) << "robot " << id;
    differing_from_fresh += a.camera().yuv() != c.camera().yuv() ? 1 : 0;
  }
  EXPECT_GT(differing_from_fresh, 0);  // the history matters
}

}  // namespace
}  // namespace legged::worldsim
