// The seed's Robot Recognition Algorithm (report section 4.3), run last in
// object recognition: a robot of each team from its uniform patches, its
// distance from the patches' average size and the IR range finder.
//
// REQUIRES: the blobs of one image, the IR reading taken with it, the
//           image's CameraView (camera-to-neck transform from tilt, pan and
//           roll), the robot model (body geometry, IR limits) and
//           RobotRecognitionParams (the distance curve: the one loaded
//           from configs/vision/robot_distance.yaml, robot_distance_file.h).
// PROVIDES: recognise_robot(): for one team colour, nothing or a
//           RobotPercept (robot/perception/percepts.h):
//   1. group_uniform_patches (uniform_patches.h): noise floor, counted
//      patches, avg_pixels;
//   2. visualDist = A [ln(B / avg_pixels)]^C (robot_distance.h);
//   3. heading from the camera = the horizontal angle of the patches'
//      centroid off the optical axis; fuse_ir replaces visualDist by the IR
//      reading by the seed's two rules;
//   4. sanity checks (robot_sanity_checks.h): within max_range_m, uniform
//      height consistent with the distance, below the horizon;
//   5. the point on the ray through the centroid at that horizontal
//      distance from the camera, measured from the neck (CameraView).
//   confidence (the seed gives no robot factor; ours): 1000 from the IR,
//   else 1000 * (1 - |ln(height ratio)| / ln(max_height_ratio)), how well
//   the band's apparent height agrees with the distance.
// Pure.
#pragma once

#include <optional>

#include "common/config/robot_model.h"
#include "common/core/blob.h"
#include "robot/perception/camera_view.h"
#include "robot/perception/percepts.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/perception/robots/uniform_patches.h"

namespace legged::robot {

struct RobotRecognitionParams {
  RobotDistanceFit fit;  // the robot's: loaded (robot_distance_file.h), not this default
  UniformPatchParams patches;
  IrFusionRules ir_rules;
  double max_range_m = 0.60;       // the seed's long-range cut
  double max_height_ratio = 2.0;   // partially-on-camera test
};

// The parameters the robot runs with: curve `fit` (the loaded one) and the
// seed's rules.
RobotRecognitionParams robot_recognition_params(const RobotDistanceFit& fit);

std::optional<RobotPercept> recognise_robot(const BlobList& blobs, TeamColour team, double ir_range_m,
                                            const CameraView& view, const RobotModel& model,
                                            const RobotRecognitionParams& params);

}  // namespace legged::robot
