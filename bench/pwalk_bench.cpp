// PWalk cost per 8 ms effector frame: the locus point, the ground-to-leg
// transform and IK for all four legs (target: well under 1 us a frame), and
// a whole PWalk tick (5 frames plus head and odometry) for comparison.
#include <benchmark/benchmark.h>

#include <array>

#include "common/body/body_geometry.h"
#include "common/body/leg_kinematics.h"
#include "robot/motion/pwalk/pwalk.h"

namespace {

using namespace legged::body;          // NOLINT: benchmark file, not a header
using namespace legged::robot::pwalk;  // NOLINT: benchmark file, not a header

void BM_LocusAndIkFourLegsOneFrame(benchmark::State& state) {
  const ParaWalkParams p = default_params(legged::WalkType::kFastTrot);
  const StepMotion motion{40.0, 10.0, 0.1};
  std::array<PawLocus, kNumLegs> locus;
  std::array<LegModel, kNumLegs> model;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool front = is_front(leg);
    locus[leg] = make_paw_locus(leg, motion, front ? p.ffo_mm : p.bfo_mm, front ? p.fso_mm : p.bso_mm,
                                front ? p.hdf_mm : p.hdb_mm);
    model[leg] = leg_model(leg);
  }
  const double pitch = body_pitch_rad(p.hf_mm, p.hb_mm);
  int t = 0;
  for (auto _ : state) {
    t = t == 2 * p.pg ? 1 : t + 1;
    const double canter = canter_offset_mm(p.pg, t);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool leads = leg == kFrontLeft || leg == kRearRight;
      const GroundPointMm g = locus_point(locus[leg], p.pg, leads ? t : t + p.pg);
      const double height = (is_front(leg) ? p.hf_mm : p.hb_mm) + canter;
      LegIkResult ik = leg_ik(ground_to_leg(g, height, pitch), model[leg]);
      benchmark::DoNotOptimize(ik);
    }
  }
}
BENCHMARK(BM_LocusAndIkFourLegsOneFrame);

void BM_PWalkTick(benchmark::State& state) {
  PWalk walk;
  const ParaWalkParams p = make_para_walk(legged::WalkType::kFastTrot, 4, 1, 10, 73, 97, 16, 19, 33, 20, -35, 20);
  for (auto _ : state) {
    walk.request(p);
    auto frames = walk.next_tick();
    benchmark::DoNotOptimize(frames);
  }
}
BENCHMARK(BM_PWalkTick);

}  // namespace

BENCHMARK_MAIN();
