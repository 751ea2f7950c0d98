// Generated samples for the robot distance curve: one robot placed at a
// known distance in front of a viewer, rendered by the image camera,
// classified with a colour table and reduced to the RRA's feature.
//
// REQUIRES: the field, the robot model, a colour table, RobotSampleParams.
// PROVIDES: render_robot_samples(): params.count samples; sample i depends
//   only on (seed, i). The viewer stands at a random place on the field
//   with a random head pan and tilt; one other robot (random wire id, so
//   either team) stands at a random heading with its centre a random
//   horizontal distance [min_centre_m, max_centre_m] from the camera,
//   within +-max_bearing_rad of the optical axis; the others are off the
//   field. Lighting cycles through params.lighting; noise is seeded by
//   (seed, viewer, tick = i). Per sample: the true distance (horizontal,
//   camera to the nearest point of the robot's body: what the RRA and the
//   IR measure), the robot's team and group_uniform_patches of its colour,
//   and whether the patches are whole in the image (no image edge cut).
//   Samples whose robot would stand off the field are redrawn.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/perception/robots/uniform_patches.h"
#include "robot/vision/colour_table.h"

namespace legged::tools {

struct RobotSampleParams {
  uint64_t seed = 4300;  // held apart from the colour table's 2000 and vision-eval's 77
  int count = 1500;
  std::vector<double> lighting = {1.0, 0.85, 0.7};
  double noise_sigma = 2.0;
  double min_centre_m = 0.15;
  double max_centre_m = 0.95;
  double max_bearing_rad = 0.35;
};

struct RobotSample {
  double true_distance_m = 0.0;
  TeamColour team = TeamColour::kRed;
  robot::UniformPatches patches;
  bool whole_in_view = false;
  double lighting = 1.0;
};

std::vector<RobotSample> render_robot_samples(const FieldModel& field, const RobotModel& model,
                                              std::shared_ptr<const robot::vision::ColourTable> table,
                                              const RobotSampleParams& params);

}  // namespace legged::tools
