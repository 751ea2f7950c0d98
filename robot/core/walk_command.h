// The walk the behaviour asks the motion stage for, SI per step (one half
// locus cycle): the behaviour's output, the motion stage's input, and the
// walk request ActuatorCommand echoes for logs. Plain value.
#pragma once

#include <cstdint>

#include "common/core/walk_type.h"

namespace legged::robot {

// How the head target of a WalkCommand is meant (the wire's head_type, by
// the same numbers): no head move, relative to the current pose, or an
// absolute pose.
enum class HeadType : uint8_t { kNone = 0, kRelative = 1, kAbsolute = 2 };

// The walk PWalk is asked for, SI per step (one half locus cycle).
struct WalkCommand {
  WalkType walk_type = WalkType::kTrot;
  double forward_m_per_step = 0.0;
  double left_m_per_step = 0.0;
  double turn_ccw_rad_per_step = 0.0;
  double step_period_s = 0.64;
  HeadType head_type = HeadType::kAbsolute;
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double mouth_rad = 0.0;
};

}  // namespace legged::robot
