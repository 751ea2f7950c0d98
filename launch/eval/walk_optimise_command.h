// `legged walk-optimise`: searches PG and the stance of one walk type for
// the fastest stable forward walk (walk_optimise.h, a seeded (1+1)-ES),
// prints the seed defaults against the best found (cm/min, parameters),
// and with --out writes the best as a walk profile
// (robot/motion/walk_profile.h) with its own fitted odometry calibration
// (walk_calibration.h), for a team config's walk.profile. --json prints one
// JSON object as the last line of stdout:
//   {"walk_type","seed","evaluations","feasible","measure_s",
//    "seed_defaults":{"forward_cm_per_min","params":{...}},
//    "best":{"forward_cm_per_min","left_cm_per_min","turn_deg_per_s",
//    "params":{"pg",...}},"speedup","improvements":[{"evaluation","forward_cm_per_min"}],
//    "profile":FILE or null,"targets":{}} (the search states no target).
// Progress on stderr every 10 evaluations. Errors: "error: <where>:
// <what>", exit 2 for bad input, 1 when --out cannot be written.
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct WalkOptimiseOptions {
  int walk_type = 0;
  uint64_t seed = 1;
  int evaluations = 150;
  double measure_s = 6.0;
  double sigma = 0.15;
  std::string out;
  std::string config_dir;
  ReportOptions report;  // --json (no targets stated)
};

void add_walk_optimise_options(CLI::App& sub, WalkOptimiseOptions& o);
int run_walk_optimise(WalkOptimiseOptions o);

}  // namespace legged::launch
