// `legged kick-eval`: seeded kicks from the seed's set-up (kick_eval.h),
// under the world's kick model, against the seed's "about 80 %" (section
// 6.4): per lateral offset of the ball, the share of kicks that move it
// forward over 1 m within +-15 degrees of the aim, the mean distance and
// the mean direction error.
//
//   --model triggered|legs   the world's kick: the trigger with its success
//                            probability (the default world), or the front
//                            forearms' contact (worldsim/physics/
//                            leg_ball_contact.h)
//   --team T                 the kicking team's config (stance, motion)
//   --kicks N --seed S       kicks per offset, and their seeds
//   --offsets-mm a,b,...     the ball's lateral offsets (default 0,10,20,30)
// Target: the rate at offset 0 within 10 points of 80 % (the seed's); exit 1
// when it is missed, 0 when met or with --no-targets. With --json one JSON
// object is the last line of stdout: {"model","team","seed","kicks",
// "offsets":[{"offset_mm","rate","successes","mean_distance_m",
// "mean_abs_angle_deg"}],"targets":{...}}. Errors "error: kick-eval: <what>"
// on stderr, exit 2. Progress on stderr, a line per offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct KickEvalOptions {
  std::string model = "legs";
  std::string team = "unsw";
  int kicks = 200;
  uint64_t seed = 1;
  std::vector<double> offsets_mm = {0.0, 10.0, 20.0, 30.0};
  std::string config_dir;
  ReportOptions report;
};

void add_kick_eval_options(CLI::App& sub, KickEvalOptions& o);
int run_kick_eval(KickEvalOptions o);

}  // namespace legged::launch
