// Rendering a labelled frame set in memory: N views from sample_view(),
// each through the image camera at one of the given lighting levels (frame
// i uses lighting[i % count]), with its ground-truth labels and objects.
//
// REQUIRES: field, robot model, RenderSetParams.
// PROVIDES: a FrameSet ready for write_frame_set() or for training.
// Deterministic for params.seed; frame i depends only on (seed, i) and the
// camera settings, not on the number of frames.
#pragma once

#include <cstdint>
#include <vector>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "tools/frames/frame_set.h"

namespace legged::tools {

struct RenderSetParams {
  int frames = 100;
  uint64_t seed = 1;
  std::vector<double> lighting = {1.0};
  int width_px = 88;
  int height_px = 60;
  double noise_sigma = 2.0;
  double max_angular_speed_radps = 0.0;
};

// An error names a bad parameter ("render: ...").
Expected<FrameSet> render_frame_set(const FieldModel& field, const RobotModel& model, const RenderSetParams& params);

}  // namespace legged::tools
