// What the robot believes about its pose and the ball, field frame
// (DESIGN section 5): the world model's summary for RobotStatus and the
// team report. Metres, radians; confidences 0..1000. Plain value.
#pragma once

#include "common/core/geometry.h"

namespace legged::robot {

// The robot's belief, field frame (for RobotStatus).
struct Belief {
  Pose2D pose;
  double pose_confidence = 0.0;   // 0..1000
  bool ball_known = false;
  Vec2 ball_m;
  double ball_confidence = 0.0;   // 0..1000
};

}  // namespace legged::robot
