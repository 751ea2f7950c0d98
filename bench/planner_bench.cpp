// Google Benchmark of the obstacle challenge's path planner
// (robot/behaviour/planning/path_planner.h): ns per plan_path() call on
// seeded layouts of the seed's setup (one obstacle on the halfway line, one
// on the penalty line, the robot in the back half, the destination beyond),
// and on layouts of four obstacles.
//
//   build/bin/planner_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <vector>

#include "common/core/rng.h"
#include "common/field/field_model.h"
#include "robot/behaviour/planning/path_planner.h"

namespace legged::robot::behaviour::planning {
namespace {

struct Layout {
  Vec2 from, to;
  std::vector<Vec2> obstacles;
};

// extra_obstacles anywhere in mid-field on top of the challenge's two.
std::vector<Layout> challenge_layouts(const FieldModel& field, int extra_obstacles, uint64_t seed) {
  RngStream rng(seed, 1);
  const double penalty_line_x = field.half_length_m() - field.def().penalty_depth_m;
  std::vector<Layout> layouts;
  while (layouts.size() < 256) {
    Layout l;
    l.from = {rng.uniform(-1.2, -0.5), rng.uniform(-0.7, 0.7)};
    l.to = {rng.uniform(penalty_line_x + 0.1, 1.2), rng.uniform(-0.5, 0.5)};
    l.obstacles = {{0.0, rng.uniform(-0.4, 0.4)}, {penalty_line_x, rng.uniform(-0.4, 0.4)}};
    for (int i = 0; i < extra_obstacles; ++i) l.obstacles.push_back({rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6)});
    bool clear = true;
    for (const Vec2& o : l.obstacles) clear = clear && (o - l.from).norm() > 0.35;
    if (clear) layouts.push_back(l);
  }
  return layouts;
}

void run(benchmark::State& state, const std::vector<Layout>& layouts) {
  const FieldModel field;
  const PlannerParams params;
  size_t i = 0, detours = 0, found = 0;
  for (auto _ : state) {
    const Layout& l = layouts[i++ % layouts.size()];
    const PathPlan plan = plan_path(field, l.from, l.to, l.obstacles, params);
    detours += !plan.direct;
    found += plan.found;
    benchmark::DoNotOptimize(plan.waypoint_m);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["detour_fraction"] = static_cast<double>(detours) / n;
  state.counters["found_fraction"] = static_cast<double>(found) / n;
}

void BM_PlanPathChallengeTwoObstacles(benchmark::State& state) { run(state, challenge_layouts(FieldModel(), 0, 7)); }
BENCHMARK(BM_PlanPathChallengeTwoObstacles);

void BM_PlanPathFourObstacles(benchmark::State& state) { run(state, challenge_layouts(FieldModel(), 2, 8)); }
BENCHMARK(BM_PlanPathFourObstacles);

void BM_PlanPathDirectNoObstacles(benchmark::State& state) {
  std::vector<Layout> layouts = challenge_layouts(FieldModel(), 0, 9);
  for (Layout& l : layouts) l.obstacles.clear();
  run(state, layouts);
}
BENCHMARK(BM_PlanPathDirectNoObstacles);

}  // namespace
}  // namespace legged::robot::behaviour::planning

BENCHMARK_MAIN();
