#include "robot/motion/pwalk/head_motion.h"

#include <algorithm>

#include "common/core/geometry.h"
#include "robot/motion/pwalk/para_walk_params.h"

namespace legged::robot::pwalk {

std::array<HeadPose, kFramesPerTick> plan_head_tick(const HeadPose& current, int head_type, double tilt_deg,
                                                    double pan_deg, const HeadDef& limits) {
  std::array<HeadPose, kFramesPerTick> frames;
  frames.fill(current);
  HeadPose target = current;
  switch (head_type) {
    case kHeadRelative:
      target = {current.tilt_rad + deg_to_rad(tilt_deg), current.pan_rad + deg_to_rad(pan_deg)};
      break;
    case kHeadAbsolute:
    case kHeadAbsoluteSteps:
      target = {deg_to_rad(tilt_deg), deg_to_rad(pan_deg)};
      break;
    default:
      return frames;
  }
  target.tilt_rad = std::clamp(target.tilt_rad, limits.tilt_min_rad, limits.tilt_max_rad);
  target.pan_rad = std::clamp(target.pan_rad, limits.pan_min_rad, limits.pan_max_rad);
  for (int i = 0; i < kFramesPerTick; ++i) {
    const double w = head_type == kHeadAbsolute ? 1.0 : static_cast<double>(i + 1) / kFramesPerTick;
    frames[i] = {current.tilt_rad + (target.tilt_rad - current.tilt_rad) * w,
                 current.pan_rad + (target.pan_rad - current.pan_rad) * w};
  }
  frames[kFramesPerTick - 1] = target;  // exact, no rounding drift across ticks
  return frames;
}

}  // namespace legged::robot::pwalk
