#include "robot/perception/robots/recognise_robots.h"

#include <algorithm>
#include <cmath>

#include "robot/perception/robots/robot_sanity_checks.h"

namespace legged::robot {

RobotRecognitionParams robot_recognition_params(const RobotDistanceFit& fit) {
  RobotRecognitionParams p;
  p.fit = fit;
  return p;
}

std::optional<RobotPercept> recognise_robot(const BlobList& blobs, TeamColour team, double ir_range_m,
                                            const CameraView& view, const RobotModel& model,
                                            const RobotRecognitionParams& params) {
  const ColourClass colour = team == TeamColour::kRed ? ColourClass::kRobotRed : ColourClass::kRobotBlue;
  const UniformPatches patches = group_uniform_patches(blobs, colour, params.patches);
  if (patches.empty()) return std::nullopt;

  const double visual_m = visual_distance_m(params.fit, patches.avg_pixels);
  const double heading_rad = std::atan2(-(patches.centroid_x_px - view.width_px() / 2.0), view.fx());
  const FusedDistance fused = fuse_ir(visual_m, ir_range_m, heading_rad, model.ir, params.ir_rules);

  if (!within_robot_range(fused.distance_m, params.max_range_m)) return std::nullopt;
  if (!uniform_below_horizon(patches, view)) return std::nullopt;
  if (!uniform_height_consistent(patches, fused.distance_m, view, model.body, params.max_height_ratio)) {
    return std::nullopt;
  }

  RobotPercept r;
  r.team = team;
  r.camera_distance_m = fused.distance_m;
  r.heading_from_camera_rad = heading_rad;
  r.from_ir = fused.from_ir;
  r.patches = static_cast<int>(patches.blob_indices.size());
  r.avg_pixels = patches.avg_pixels;
  view.measure_point(
      view.point_at_horizontal(view.ray(patches.centroid_x_px, patches.centroid_y_px), fused.distance_m),
      &r.object);
  r.object.seen = true;
  r.object.blob_index = patches.blob_indices.front();
  if (fused.from_ir) {
    r.object.confidence = 1000.0;
  } else {
    const double ratio = uniform_height_ratio(patches, fused.distance_m, view, model.body);
    const double agreement = 1.0 - std::abs(std::log(std::max(ratio, 1e-9))) / std::log(params.max_height_ratio);
    r.object.confidence = 1000.0 * std::clamp(agreement, 0.0, 1.0);
  }
  return r;
}

}  // namespace legged::robot
