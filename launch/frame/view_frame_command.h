// `legged view-frame`: one frame of what a robot sees, as the seed's
// Figure 7 (robot/perception/figure/frame_figure.h): the image camera's
// frame of sampled view --frame of --seed (the views render_frames and
// vision-eval use: frame I of seed S is the same view everywhere), classified
// with the colour table, blobs formed and recognised; written as
// DIR/view-seed<S>-frame<I>.png, with the recognised objects printed
// (distance, bearing, confidence) beside what is truly in view.
// Errors: "error: <where>: <what>" on stderr, exit 2.
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace legged::launch {

struct ViewFrameOptions {
  uint64_t seed = 77;
  int frame = 0;
  double lighting = 1.0;
  double noise = 2.0;
  int scale = 4;
  std::string out_dir = ".";
  std::string colour_table;  // empty: the default
  std::string config_dir;
};

void add_view_frame_options(CLI::App& sub, ViewFrameOptions& o);
int run_view_frame(ViewFrameOptions o);

}  // namespace legged::launch
