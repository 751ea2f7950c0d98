#include "robot/perception/robots/robot_sanity_checks.h"

#include <cmath>

namespace legged::robot {

bool within_robot_range(double distance_m, double max_range_m) { return distance_m <= max_range_m; }

double uniform_height_ratio(const UniformPatches& patches, double camera_distance_m, const CameraView& view,
                            const BodyDef& body) {
  const double u = patches.centroid_x_px;
  const double measured =
      elevation_of(view.ray(u, patches.y_min_px)) - elevation_of(view.ray(u, patches.y_max_px + 1.0));
  const double eye_z = view.position_m().z, d = std::max(camera_distance_m, 1e-3);
  const double z_bottom = body.uniform_height_m, z_top = body.uniform_height_m + body.uniform_size_m;
  const double expected = std::atan2(z_top - eye_z, d) - std::atan2(z_bottom - eye_z, d);
  return measured / std::max(expected, 1e-9);
}

bool uniform_height_consistent(const UniformPatches& patches, double camera_distance_m, const CameraView& view,
                               const BodyDef& body, double max_ratio) {
  const double ratio = uniform_height_ratio(patches, camera_distance_m, view, body);
  if (ratio > max_ratio) return false;
  const bool cut_vertically = patches.y_min_px <= 0 || patches.y_max_px >= view.height_px() - 1;
  return cut_vertically || ratio >= 1.0 / max_ratio;
}

bool uniform_below_horizon(const UniformPatches& patches, const CameraView& view) {
  return elevation_of(view.ray(patches.centroid_x_px, patches.y_max_px + 1.0)) < 0.0;
}

}  // namespace legged::robot
