// `legged vision-eval`: the onboard vision on held-out rendered images
// (vision_eval.h) at full, 70 % and 40 % light; prints a table per level and
// whether its targets are met, and with --json one JSON object as
// the last line of stdout:
//   {"seed":N,"frames_per_level":N,"colour_table":PATH,"held_out":bool,
//    "hall_seed":N,"light_warmth":W,
//    "levels":[{"lighting","pixel_accuracy","class_accuracy":{class:acc},
//      "ball_recall","ball_precision","ball_positive_frames",
//      "false_balls_per_frame","no_ball_frames","median_rel_error":{"ball",
//      "beacon","goal"},"beacon_frame_recall","beacon_frames",
//      "beacons_misidentified","goals_wrong_colour",
//      "confusion":{true class:{classified as: pixels}}}],
//    "targets":{name:{"value","bound","limit","met"}}}
// Targets, each judged when its lighting level was evaluated: pixel
// accuracy >= 97 % at full light, >= 90 % at 70 % and at 55 %; ball recall
// >= 95 % at full light and at 55 %, >= 80 % at 40 %; beacons recognised in
// >= 80 % of the frames that show one at 55 %; false balls <= 1 % of
// the frames without a ball at full light, <= 2 % at 40 %; the median beacon
// distance error <= 10 % at full light; no beacon or goal misidentified at
// any level.
// Exit: 0 when every judged target is met (or with --no-targets), 1 when
// one is missed; errors "error: <where>: <what>" on stderr, exit 2.
// Progress on stderr.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "launch/eval/target_sheet.h"

namespace CLI {
class App;
}

namespace legged::launch {

struct VisionEvalOptions {
  uint64_t seed = 77;
  int frames = 1000;  // per lighting level
  std::vector<double> lighting = {1.0, 0.7, 0.4};
  double noise = 2.0;
  uint64_t hall_seed = 2000;  // the hall behind the walls (the default table's is 2000)
  double light_warmth = 0.0;  // the light's colour: > 0 warmer, < 0 whiter than the training light
  std::string colour_table;  // empty: the default table
  std::string config_dir;
  bool confusion = false;   // print the misclassified pixels per level
  ReportOptions report;
};

void add_vision_eval_options(CLI::App& sub, VisionEvalOptions& o);
int run_vision_eval(VisionEvalOptions o);

}  // namespace legged::launch
