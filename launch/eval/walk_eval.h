// The walk evaluation harness behind `legged walk-eval`: PWalk driven
// directly, bodies moved by their legs in the simulated world
// (PhysicsDef::legs_move_bodies), ground truth against the seed's speeds
// and against PWalk's own odometry (calibrated by the robot model's
// odometry_calibration). One process (DESIGN section 3).
//
// REQUIRES: a WalkEvalSetup (field, robot model, physics with the leg
//           model's motor speed limit and slip, seed, durations) and, per
//           trial, a WalkTrialSpec (a ParaWalkParams request repeated every
//           tick).
// PROVIDES: WalkTrialResult: forward, sideways and turning speed from
//           ground truth over the measured time (the motion of each tick
//           in the body frame at its start, summed, so a slow heading drift
//           does not hide forward speed), and odometry error: the distance
//           between where PWalk's odometry and the truth put the robot, as
//           % of the distance walked, and the heading error, in degrees and
//           in degrees per full turn walked.
// A trial is a set piece on the lockstep engine (engine/session.h): red-1
// alone on the field, its commands written by PWalk in place of a brain and
// sent as the wire carries them, the ball in a corner,
// warmup_s of walking (the stance change from PWalk's initial trot stand
// and the first half cycle) and then measure_s measured.
// Pure and deterministic: the same setup and spec give the same result.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/motion/pwalk/para_walk_params.h"
#include "worldsim/physics/world.h"

namespace legged::eval {

struct WalkEvalSetup {
  FieldModel field;
  RobotModel robot;
  worldsim::PhysicsDef physics = default_walk_physics();
  uint64_t seed = 1;
  double warmup_s = 1.0;
  double measure_s = 10.0;

  // PhysicsDef defaults with legs_move_bodies on.
  static worldsim::PhysicsDef default_walk_physics();
};

struct WalkTrialSpec {
  std::string name;                   // e.g. "fast_trot_forward"
  robot::pwalk::ParaWalkParams params;
  Pose2D start{-1.1, 0.0, 0.0};       // field frame
};

// For each walk type (0 fast trot, 1 trot) with its table defaults: full
// forward stride (10 cm per step, validate()'s limit), sideways 4 cm per
// step (the appendix's range) and turning on the spot (30 deg per step
// fast trot, 40 deg trot: the appendix's ranges).
std::vector<WalkTrialSpec> default_walk_trials();

struct WalkTrialResult {
  std::string name;
  WalkType walk_type = WalkType::kTrot;
  int pg = 0;
  double commanded_forward_cm_per_min = 0.0;  // per step / step time: what a perfect walk gives
  double commanded_left_cm_per_min = 0.0;
  double commanded_turn_deg_per_s = 0.0;
  double forward_cm_per_min = 0.0;            // ground truth
  double left_cm_per_min = 0.0;
  double turn_deg_per_s = 0.0;
  double distance_m = 0.0;                    // path length walked (truth)
  double turned_deg = 0.0;                    // heading change (truth, unwrapped)
  double odometry_position_error_m = 0.0;
  double odometry_position_error_pct = 0.0;   // of distance_m (0 when it is ~0)
  double odometry_heading_error_deg = 0.0;    // signed, odometry - truth
  double odometry_heading_error_deg_per_turn = 0.0;  // per 360 deg turned (0 when not turning)
  int clamped_frames = 0;                     // frames with any IK target clamped
  // Non-empty: the trial stopped because the engine refused a frame or a
  // command (the parts disagree); the figures are then not valid.
  std::string error;
};

WalkTrialResult run_walk_trial(const WalkEvalSetup& setup, const WalkTrialSpec& spec);

}  // namespace legged::eval
