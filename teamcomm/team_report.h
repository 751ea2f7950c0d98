// What one robot tells its teammates (seed chapter 11's future work, made
// real): the pure, DDS-free form of msg::TeamMessage, field frame, SI.
//
// The behaviour fills RobotOutputs::team_report every tick; teamcomm/
// decides when it goes on the wire (a few times a second) and which reports
// reach RobotInputs::teammates (only from the robot's own team, only well
// formed, delivered so that the same seed gives the same match).
#pragma once

#include <cstdint>

#include "common/core/geometry.h"
#include "common/core/robot_id.h"

namespace legged::teamcomm {

enum class Role : uint8_t { kForward = 0, kGoalie = 1 };
enum class Intention : uint8_t { kNone = 0, kGoingForBall = 1, kSupporting = 2 };

struct TeamReport {
  RobotId sender;                 // team and player of the robot that sent it
  int64_t tick = -1;              // the tick it was made at
  Pose2D pose;                    // field frame (DESIGN section 5)
  double pose_confidence = 0.0;   // 0..1000
  bool ball_known = false;
  Vec2 ball_m;                    // field frame
  double ball_confidence = 0.0;   // 0..1000
  double ball_age_s = 0.0;        // since the sender last saw the ball
  Role role = Role::kForward;
  Intention intention = Intention::kNone;
};

}  // namespace legged::teamcomm
