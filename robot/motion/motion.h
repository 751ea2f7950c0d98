// The thin motion stage, for a world run with legs off (worldsim --legs
// off): the same inputs and output as the PWalk stage (pwalk_motion.h),
// with standing legs and odometry equal to the commanded speed.
//
// REQUIRES: the WalkCommand of this tick, the current joint readings, the
//           robot model (head limits and speed, the direct walk's body speed
//           caps) and the team's TeamWalkDef (its step period when the command
//           carries none).
// PROVIDES: MotionOutput:
//   - frames: the 5 effector frames (8 ms each) of the tick. Legs hold
//     kStandingLegRad (a plausible crouched stand: rotators 0, shoulders
//     swung slightly forward, knees bent). The head moves from its reading
//     toward the commanded target (absolute for HeadType::kAbsolute, relative to the
//     reading for 1, held for 0) in 5 equal increments, the whole move
//     limited to head.max_speed_radps x 40 ms and each target clamped to the
//     head limits. Roll 0; mouth as commanded.
//   - odometry: the commanded body velocity (per step / step period, each
//     axis capped by RobotModel::walk) times the 40 ms tick, in the robot
//     frame at the start of the tick. Zero for WalkType::kHeadOnly.
// Pure.
#pragma once

#include <array>

#include "common/config/robot_model.h"
#include "robot/motion/team_walk_def.h"
#include "common/core/timing.h"
#include "robot/core/odometry.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"

namespace legged::robot {

constexpr int kFramesPerTick = 5;

// Per leg (FL, FR, RL, RR): rotator, shoulder, knee, in radians.
constexpr std::array<double, 12> kStandingLegRad = {0.0, 0.20, 0.50, 0.0, 0.20, 0.50,
                                                    0.0, -0.20, 0.70, 0.0, -0.20, 0.70};

struct MotionOutput {
  std::array<JointAngles, kFramesPerTick> frames;
  Odometry odometry;
};

MotionOutput run_motion(const WalkCommand& cmd, const JointAngles& current, const RobotModel& model,
                        const TeamWalkDef& walk);

}  // namespace legged::robot
