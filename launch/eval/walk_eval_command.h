// `legged walk-eval`: runs the walk trials (walk_eval.h) with bodies moved
// by their legs, prints a table and the seed targets, and with --json one
// JSON object as the last line of stdout:
//   {"seed":N,"physics":{"leg_joint_max_speed_dps","leg_slip_fraction",...},
//    "results":[{"name","walk_type","pg","forward_cm_per_min",
//    "left_cm_per_min","turn_deg_per_s","odometry_position_error_pct",
//    "odometry_heading_error_deg","odometry_heading_error_deg_per_turn",...}],
//    "targets":{"fast_trot_forward_cm_per_min":{"value","bound":"within","limit",
//    "tolerance_fraction","met"},...},
//    "odometry_calibration":{"fast_trot":{"forward_gain",...},"trot":{...}},
//    "fitted_calibration":{"fast_trot":{"forward_gain","forward_offset_cm",
//    ...,"points":[{"axis","commanded","achieved"}]},"trot":{...}}}
// odometry_calibration is what PWalk's odometry used (robot.yaml's, or the
// identity with --no-calibration). --fit-calibration adds the sweep of
// walk_calibration.h per walk type and prints the fitted equations as the
// odometry_calibration section of robot.yaml (fitted_calibration in JSON).
// Targets (seed 6.2.4 and the appendix): fast trot about 1200 cm/min, trot
// about 850 cm/min, each within 15 %, at full forward stride.
// --motor-dps, --slip, --ground-mm and --no-noise override the world's leg model for calibration.
// Errors: "error: <where>: <what>" on stderr, exit 2 for bad input; exit 1
// when a speed target is missed (0 with --no-targets). Progress on stderr, one line per trial.
#pragma once

#include <cstdint>
#include <string>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct WalkEvalOptions {
  uint64_t seed = 1;
  double measure_s = 10.0;
  double motor_dps = -1.0;  // < 0: PhysicsDef default
  double slip = -1.0;       // < 0: PhysicsDef default
  double ground_mm = -1.0;  // < 0: PhysicsDef default
  bool no_noise = false;    // random slip off (walk_*_noise_fraction 0)
  bool no_calibration = false;   // identity odometry calibration
  bool fit_calibration = false;  // also fit the calibration equations
  std::string config_dir;
  ReportOptions report;
};

void add_walk_eval_options(CLI::App& sub, WalkEvalOptions& o);
int run_walk_eval(WalkEvalOptions o);

}  // namespace legged::launch
