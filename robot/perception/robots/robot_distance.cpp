#include "robot/perception/robots/robot_distance.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {

double visual_distance_m(const RobotDistanceFit& fit, double avg_pixels) {
  const double log_arg = std::log(fit.b_px / std::max(avg_pixels, 1e-9));
  return fit.a_m * std::pow(std::max(log_arg, kMinLogArgument), fit.c);
}

FusedDistance fuse_ir(double visual_m, double ir_range_m, double heading_from_camera_rad, const IrDef& ir,
                      const IrFusionRules& rules) {
  const bool reading = ir_range_m >= ir.min_range_m && ir_range_m <= ir.max_range_m;
  if (reading) {
    const bool a_bit_shorter = ir_range_m < visual_m && visual_m - ir_range_m <= rules.max_ir_shortfall_m;
    const bool close_ahead =
        ir_range_m < rules.close_ir_m && std::abs(heading_from_camera_rad) < rules.straight_ahead_rad;
    if (a_bit_shorter || close_ahead) return {ir_range_m, true};
  }
  return {visual_m, false};
}

}  // namespace legged::robot
