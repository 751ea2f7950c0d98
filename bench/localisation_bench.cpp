// One camera frame's localisation update (odometry + one beacon
// observation + reading the estimate) for the seed's method and for Monte
// Carlo localisation at its default sample count.
#include <benchmark/benchmark.h>

#include "common/field/field_model.h"
#include "robot/localisation/mcl/mcl_localiser.h"
#include "robot/localisation/seed/seed_localiser.h"

namespace {

using namespace legged;                       // NOLINT: benchmark program
using namespace legged::robot::localisation;  // NOLINT

LandmarkObservations one_beacon(const TeamLandmarks& lm, const Pose2D& robot, int index) {
  const Vec2 rel = robot.to_relative(lm.beacons_m[index]);
  LandmarkObservations o;
  o.beacons.push_back({index, rel.norm(), rel.angle_rad(), 800.0});
  return o;
}

template <typename L>
void run_frames(benchmark::State& state, L& loc, const TeamLandmarks& lm) {
  Pose2D truth{0.6, 0.0, kPi / 2};
  int frame = 0;
  for (auto _ : state) {
    truth = truth.moved_by(0.01, 0.0, 0.01 / 0.6);
    loc.odometry(0.01, 0.0, 0.01 / 0.6);
    loc.observe(one_beacon(lm, truth, frame++ % 6));
    benchmark::DoNotOptimize(loc.estimate());
  }
}

void BM_SeedLocaliserFrame(benchmark::State& state) {
  const TeamLandmarks lm = make_team_landmarks(FieldModel(), true);
  SeedLocaliser loc(lm);
  loc.reset({0.6, 0.0, kPi / 2});
  run_frames(state, loc, lm);
}
BENCHMARK(BM_SeedLocaliserFrame);

void BM_MclLocaliserFrame(benchmark::State& state) {
  const TeamLandmarks lm = make_team_landmarks(FieldModel(), true);
  MclParams p;
  p.num_particles = static_cast<int>(state.range(0));
  MclLocaliser loc(lm, p, RngStream(1, RngEntity::kRobotBase, 1));
  loc.reset({0.6, 0.0, kPi / 2});
  run_frames(state, loc, lm);
}
BENCHMARK(BM_MclLocaliserFrame)->Arg(300)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
