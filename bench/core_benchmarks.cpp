// Google Benchmark programs for the pure cores: the fast blob
// camera (one robot's view), one physics tick of the world, one robot brain
// cycle. The match-throughput benchmark (match_throughput.cpp) measures the
// whole system over DDS.
//
//   build/bin/core_benchmarks [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include "common/config/config_paths.h"
#include "common/core/rng.h"
#include "common/field/kickoff.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/robots/robot_distance_file.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/physics/world.h"

namespace legged {
namespace {

// A mid-game scene: robots around the ball, some facing it.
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

void BM_BlobCameraRenderOneRobot(benchmark::State& state) {
  const FieldModel field;
  const RobotModel model;
  const worldsim::BlobCamera camera(field, model);
  std::vector<worldsim::Scene> scenes;
  for (uint64_t s = 1; s <= 64; ++s) scenes.push_back(busy_scene(s));
  size_t i = 0, blobs = 0;
  for (auto _ : state) {
    const BlobList b = camera.render_blobs(scenes[i % scenes.size()], static_cast<int>(i % kMaxRobots));
    ++i;
    blobs += b.size();
    benchmark::DoNotOptimize(b.data());
  }
  state.counters["blobs_per_frame"] = static_cast<double>(blobs) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_BlobCameraRenderOneRobot);

void BM_WorldStepOneTick(benchmark::State& state) {
  worldsim::WorldDef def;
  // The direct walk (worldsim --legs off); legs_bench measures the world
  // with bodies moved by their legs, the default.
  def.physics.legs_move_bodies = false;
  worldsim::World world(def);
  std::array<worldsim::RobotCommand, kMaxRobots> commands;
  RngStream rng(5, 2);
  for (auto _ : state) {
    for (auto& c : commands) {
      c.present = true;
      c.forward_mps = rng.uniform(0.0, 0.2);
      c.turn_radps = rng.uniform(-1.0, 1.0);
    }
    world.step(commands);
  }
}
BENCHMARK(BM_WorldStepOneTick);

void BM_RobotBrainCycle(benchmark::State& state) {
  const FieldModel field;
  const RobotModel model;
  TeamConfig team;
  team.name = "bench";
  const RobotId id{TeamColour::kRed, 2};
  const auto robot_distance = robot::load_robot_distance(robot::robot_distance_path(config_dir()));
  if (!robot_distance) {
    state.SkipWithError(robot_distance.status().message().c_str());
    return;
  }
  robot::RobotBrain brain(id, team, model, field, *robot_distance, 1);
  const worldsim::BlobCamera camera(field, model);
  std::vector<robot::RobotInputs> inputs;
  for (uint64_t s = 1; s <= 64; ++s) {
    robot::RobotInputs in;
    in.tick = static_cast<int64_t>(s);
    in.game.state = PlayState::kPlaying;
    in.game.revision = 1;
    in.blobs = camera.render_blobs(busy_scene(s), id.wire());
    inputs.push_back(in);
  }
  size_t i = 0;
  for (auto _ : state) {
    robot::RobotInputs in = inputs[i % inputs.size()];
    in.tick = static_cast<int64_t>(i++);
    benchmark::DoNotOptimize(brain.step(in));
  }
}
BENCHMARK(BM_RobotBrainCycle);

}  // namespace
}  // namespace legged

BENCHMARK_MAIN();
