// The distance rules of the seed's Robot Recognition Algorithm (report
// section 4.3.2): the visual distance curve and when the IR range finder
// replaces it.
//
// REQUIRES: the curve's constants (RobotDistanceFit; the robot's are fitted
//           by tools/robot_distance_fit and read at run time from
//           configs/vision/robot_distance.yaml, robot_distance_file.h), a
//           patch group's average pixels, the IR reading and the robot's
//           heading relative to the camera.
// PROVIDES:
//   - visual_distance_m: visualDist = A * [ln(B / avgPixels)]^C, the
//     horizontal distance from the camera to the nearest surface of the
//     robot. When avgPixels >= B (closer than the curve reaches) the log is
//     taken at its floor kMinLogArgument, so the result is small, positive
//     and finite.
//   - fuse_ir: the IR reading replaces visualDist when it is a real reading
//     (within [ir.min_range_m, ir.max_range_m]) and either
//       1. it is shorter than visualDist, but by no more than
//          max_ir_shortfall_m (15 cm), or
//       2. it is shorter than close_ir_m (25 cm) and |heading| relative to
//          the camera is below straight_ahead_rad (20 degrees).
// Pure.
#pragma once

#include "common/config/robot_model.h"
#include "common/core/geometry.h"

namespace legged::robot {

// visualDist = a_m * [ln(b_px / avgPixels)]^c: a_m in metres, b_px in
// pixels, c no unit. The defaults are only a valid curve, not the robot's.
struct RobotDistanceFit {
  double a_m = 0.1;
  double b_px = 1000.0;
  double c = 1.0;
};

constexpr double kMinLogArgument = 1e-3;

double visual_distance_m(const RobotDistanceFit& fit, double avg_pixels);

struct IrFusionRules {
  double max_ir_shortfall_m = 0.15;
  double close_ir_m = 0.25;
  double straight_ahead_rad = 20.0 * kPi / 180.0;
};

struct FusedDistance {
  double distance_m = 0.0;
  bool from_ir = false;
};

FusedDistance fuse_ir(double visual_m, double ir_range_m, double heading_from_camera_rad, const IrDef& ir,
                      const IrFusionRules& rules = IrFusionRules());

}  // namespace legged::robot
