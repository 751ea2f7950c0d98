// PWalk: the parameterised walk (seed section 6.2-6.5, appendix "Source
// Code Outline"). One instance per robot; it owns the gait state.
//
// REQUIRES: ParaWalkParams requests (request()), one next_tick() per 40 ms
//           tick; PWalkConfig (leg models, head limits, odometry
//           calibration).
// PROVIDES: next_tick(): the 5 effector frames (8 ms each) of the tick,
//           and last_tick_odometry(): the body motion of that tick.
//
// LEGS. Walk types 0 and 1 trot: the diagonal pairs (FL, RR) and (FR, RL)
// run the rectangular locus (locus.h) half a cycle apart, so one pair is
// on the ground while the other returns through the air. A new leg request
// is taken only at a home position (every PG frames, when each pair is at
// the middle of its top or bottom edge); each one taken commits the legs to
// that half cycle, during which later requests only replace the pending one.
// With nothing pending at a home position the legs stand still there. Walk
// type 2 (kick.h) plays its two poses (kKickFrames) and then holds the last;
// WalkType::kHeadOnly (make_para_head) never touches the legs: a walk in
// progress finishes its half cycle and the legs then hold their last home
// pose. Paw targets go through the ground-to-leg transform
// (common/body/body_geometry.h) and IK (common/body/leg_kinematics.h); an unreachable target is clamped and flagged
// in the trace, never NaN.
//
// HEAD. Every request with head_type != 0 (head-only ones included) is
// taken at the next tick and moves the head as head_motion.h describes,
// from the head pose PWalk last commanded (it starts at tilt 0, pan 0). The
// same requests set the mouth (absolute). Roll is always 0.
//
// ODOMETRY. While a walk is stepping, each frame moves the body by 1/PG of
// the step the locus was built from, mapped through the OdometryCalibration
// of its walk type; frames of a kick or of standing move it by nothing.
// A tick's odometry is
// the composition of its 5 frames, in the robot frame at the start of the
// tick (+x forward, +y left, heading counter-clockwise; metres, radians).
//
// ERRORS. request() refuses a request that fails validate(): the previous
// requests stay in force and last_request_status() says why. Deterministic:
// the same requests give the same frames. No allocation after construction.
#pragma once

#include <array>

#include "common/body/body_geometry.h"
#include "common/body/leg_kinematics.h"
#include "common/config/robot_model.h"
#include "common/core/status.h"
#include "robot/motion/pwalk/head_motion.h"
#include "robot/motion/pwalk/locus.h"
#include "robot/motion/pwalk/para_walk_params.h"

namespace legged::robot::pwalk {

constexpr double kFrameS = 0.008;

// One effector frame; the same layout as robot::JointAngles.
struct JointFrame {
  std::array<double, 12> leg_rad{};  // FL, FR, RL, RR x (A1, A2, A3)
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double head_roll_rad = 0.0;
  double mouth_rad = 0.0;
};

struct Odometry {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dheading_rad = 0.0;
};

// Commanded-to-achieved calibration (common/config/robot_model.h), per
// axis: achieved per step = gain * commanded + offset.
using legged::OdometryCalibration;

struct PWalkConfig {
  body::LegModel front_leg = body::front_leg_model();
  body::LegModel rear_leg = body::rear_leg_model();
  HeadDef head;  // only the tilt and pan limits are used
  // By walk type: [0] fast trot, [1] trot (RobotModel::odometry_calibration,
  // or a walk profile's); identity by default.
  std::array<OdometryCalibration, kCalibratedWalkTypes> calibration{};
};

// What PWalk computed for one frame, for tests and the walk-eval tool.
struct FrameTrace {
  bool walking = false;  // the legs followed the locus this frame
  int step = 0;          // the seed's step_ (1..2PG) of FL/RR, 0 when not walking
  int pg = 0;
  std::array<body::GroundPointMm, body::kNumLegs> paw{};  // locus targets, leg ground frames
  std::array<bool, body::kNumLegs> clamped{};             // IK had to clamp the target
  double hf_mm = 0.0;                         // joint heights used (canter included)
  double hb_mm = 0.0;
};
using TickTrace = std::array<FrameTrace, kFramesPerTick>;

class PWalk {
 public:
  explicit PWalk(const PWalkConfig& config = PWalkConfig());

  // Stores the request (see the header comment for when it takes effect).
  void request(const ParaWalkParams& params);
  const Status& last_request_status() const { return last_request_status_; }

  // Advances 40 ms: 5 frames of 8 ms.
  std::array<JointFrame, kFramesPerTick> next_tick();

  Odometry last_tick_odometry() const { return odometry_; }
  const TickTrace& last_tick_trace() const { return trace_; }
  // The leg walk in force (its stroke committed until the next home).
  const ParaWalkParams& active_walk() const { return active_; }

 private:
  void start_half_cycle();
  void walk_frame(FrameTrace* trace);

  PWalkConfig config_;
  ParaWalkParams active_;  // legs (walk type 0, 1 or 2)
  ParaWalkParams pending_legs_;
  bool has_pending_legs_ = false;
  ParaWalkParams pending_head_;
  bool has_pending_head_ = false;
  Status last_request_status_;

  // Gait phase: FL/RR counter = half_ * pg + frame_in_half_.
  bool stepping_ = false;
  int half_ = 0;
  int frame_in_half_ = 0;
  int kick_frame_ = -1;  // >= 0 while kicking
  std::array<PawLocus, body::kNumLegs> locus_{};
  StepMotion step_motion_;  // the step the loci were built from

  std::array<double, 12> legs_rad_{};
  HeadPose head_;
  double mouth_rad_ = 0.0;
  Odometry odometry_;
  TickTrace trace_{};
};

}  // namespace legged::robot::pwalk
