// Head moves of one 40 ms tick (seed section 6.1 and appendix "Source Code
// Outline": hType 1 relative, 2 absolute, 3 absolute in equal increments).
//
// REQUIRES: the head's commanded pose at the start of the tick, the request's
//           head type and angles, the head limits (RobotModel HeadDef).
// PROVIDES: the head pose of each of the kFrames effector frames:
//   kHeadNone          held.
//   kHeadRelative      target = current + (tilt, pan), reached in equal
//                      increments, frame i at current + (i+1)/kFrames of it.
//   kHeadAbsolute      target in every frame.
//   kHeadAbsoluteSteps target reached in equal increments.
// Targets are clamped to the limits first, so the increments are equal even
// when the clamp cuts the move short. Roll is always 0. Pure.
#pragma once

#include <array>

#include "common/config/robot_model.h"

namespace legged::robot::pwalk {

constexpr int kFramesPerTick = 5;

struct HeadPose {
  double tilt_rad = 0.0;  // up positive
  double pan_rad = 0.0;   // left positive
};

std::array<HeadPose, kFramesPerTick> plan_head_tick(const HeadPose& current, int head_type, double tilt_deg,
                                                    double pan_deg, const HeadDef& limits);

}  // namespace legged::robot::pwalk
