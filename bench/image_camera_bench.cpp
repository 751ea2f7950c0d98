// Google Benchmark of the image camera (worldsim/camera/image_camera.h): one
// robot's YUV frame per iteration, at the three resolutions, still and
// with motion blur. Budget: six cameras a tick within a fraction of the
// ~2 ms tick, i.e. well under 40 us per 88x60 frame.
//
//   build/bin/image_camera_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <vector>

#include "common/core/rng.h"
#include "worldsim/camera/image_camera.h"

namespace legged {
namespace {

worldsim::Scene busy_scene(uint64_t seed) {
  RngStream rng(seed, 1);
  worldsim::Scene scene;
  scene.ball_m = {rng.uniform(-1.0, 1.0), rng.uniform(-0.7, 0.7)};
  for (int id = 0; id < kMaxRobots; ++id) {
    const Vec2 p{rng.uniform(-1.3, 1.3), rng.uniform(-0.85, 0.85)};
    const double heading = (scene.ball_m - p).angle_rad() + rng.uniform(-0.8, 0.8);
    scene.robots[id] = {*RobotId::from_wire(id), {p.x, p.y, heading}, rng.uniform(-0.6, 0.0),
                        rng.uniform(-0.8, 0.8), true};
  }
  return scene;
}

void BM_ImageCamera(benchmark::State& state) {
  const FieldModel field;
  const RobotModel model;
  worldsim::ImageCameraDef def;
  def.width_px = static_cast<int>(state.range(0));
  def.height_px = static_cast<int>(state.range(1));
  const double speed = static_cast<double>(state.range(2));
  const worldsim::ImageCamera camera(field, model, def);
  std::vector<worldsim::Scene> scenes;
  for (uint64_t s = 1; s <= 64; ++s) scenes.push_back(busy_scene(s));
  int64_t i = 0;
  for (auto _ : state) {
    const worldsim::YuvFrame f =
        camera.render(scenes[static_cast<size_t>(i) % scenes.size()], static_cast<int>(i % kMaxRobots), 7, i, speed);
    ++i;
    benchmark::DoNotOptimize(f.yuv.data());
  }
}
// Args: width, height, angular speed (rad/s).
BENCHMARK(BM_ImageCamera)
    ->Args({88, 60, 0})
    ->Args({88, 60, 3})
    ->Args({44, 30, 0})
    ->Args({176, 120, 0})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace legged

BENCHMARK_MAIN();
