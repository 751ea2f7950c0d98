// The seed's sanity checks of a recognised robot (report section 4.3.2),
// applied once its distance is final (visual or IR):
//   - within_robot_range: long-range detections are dropped (the seed's
//     60 cm): the distance must be at most max_range_m;
//   - uniform_height_consistent: "robots that are probably only partially on
//     camera (the number of patches is unlikely in comparison to distance)".
//     Our uniform is one band of known height (BodyDef uniform_height_m,
//     uniform_size_m) all round the body, so the test compares the angle the
//     patches span vertically with the angle that band spans at the
//     distance: a ratio above max_ratio means too few pixels for the band's
//     size (partly out of the image or hidden: the visual distance is too
//     long); below 1/max_ratio (only judged when no image edge cuts the
//     patches vertically) too many.
//   - uniform_below_horizon (ours, not the seed's): the band's lower edge
//     (uniform_height_m) is below every camera pose of the head, so the
//     patches' bottom edge must look down from the camera; uniform-coloured
//     clutter above the walls fails.
// REQUIRES: the patch group, the distance, the CameraView of the image and
//           the body geometry. Pure predicates; true = the robot passes.
#pragma once

#include "common/config/robot_model.h"
#include "robot/perception/camera_view.h"
#include "robot/perception/robots/uniform_patches.h"

namespace legged::robot {

bool within_robot_range(double distance_m, double max_range_m);

// The vertical angle the patches span over the one the band spans at
// camera_distance_m (horizontal, camera to the band's surface).
double uniform_height_ratio(const UniformPatches& patches, double camera_distance_m, const CameraView& view,
                            const BodyDef& body);

bool uniform_height_consistent(const UniformPatches& patches, double camera_distance_m, const CameraView& view,
                               const BodyDef& body, double max_ratio);

bool uniform_below_horizon(const UniformPatches& patches, const CameraView& view);

}  // namespace legged::robot
