// The world's leg-driven body update (worldsim/physics/leg_locomotion.h)
// per robot per 8 ms frame: motor speed limit on 12 joints, FK of four
// paws, ground contact and the 2D rigid fit. Frames are a recorded PWalk
// fast-trot cycle, so the ground set changes as in a match. A whole world
// tick with six robots walking on their legs is measured beside it.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "robot/motion/pwalk/pwalk.h"
#include "worldsim/physics/leg_locomotion.h"
#include "worldsim/physics/world.h"

namespace {

namespace pw = legged::robot::pwalk;
namespace ws = legged::worldsim;

std::vector<std::array<pw::JointFrame, 5>> recorded_ticks(int n) {
  pw::PWalk walk;
  pw::ParaWalkParams p = pw::default_params(legged::WalkType::kFastTrot);
  p.forward_cm = 8.0;
  p.turn_ccw_deg = 5.0;
  std::vector<std::array<pw::JointFrame, 5>> ticks;
  for (int t = 0; t < n; ++t) {
    walk.request(p);
    ticks.push_back(walk.next_tick());
  }
  return ticks;
}

void BM_LegDriveOneRobotOneFrame(benchmark::State& state) {
  const auto ticks = recorded_ticks(26);  // two whole fast-trot cycles (2 x 130 frames)
  ws::LegDrive drive;
  size_t t = 0;
  int k = 0;
  for (auto _ : state) {
    const ws::PlanarMotion m = drive.frame(ticks[t][k].leg_rad);
    benchmark::DoNotOptimize(m);
    if (++k == 5) {
      k = 0;
      t = (t + 1) % ticks.size();
    }
  }
}
BENCHMARK(BM_LegDriveOneRobotOneFrame);

void BM_WorldTickSixRobotsOnLegs(benchmark::State& state) {
  const auto ticks = recorded_ticks(26);
  ws::WorldDef def;
  def.physics.legs_move_bodies = true;
  ws::World world(def);
  std::array<ws::RobotCommand, legged::kMaxRobots> cmds{};
  size_t t = 0;
  int n = 0;
  for (auto _ : state) {
    for (auto& c : cmds) {
      c.present = true;
      c.has_leg_frames = true;
      c.walk_type = legged::WalkType::kFastTrot;
      for (int k = 0; k < 5; ++k) c.leg_frames[k] = ticks[t][k].leg_rad;
    }
    world.step(cmds);
    t = (t + 1) % ticks.size();
    if (++n == 200) {  // keep the robots on the field
      state.PauseTiming();
      for (int i = 0; i < legged::kMaxRobots; ++i) {
        world.place_robot(i, ws::default_start_pose(def.field, *legged::RobotId::from_wire(i)));
      }
      n = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_WorldTickSixRobotsOnLegs);

}  // namespace

BENCHMARK_MAIN();
