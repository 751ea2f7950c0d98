// The kick evaluation behind `legged kick-eval`: seeded kicks from the
// seed's set-up (section 6.4: the ball between the front legs, touching
// the chest), each a set piece on the lockstep engine (engine/session.h).
//
// REQUIRES: a KickEvalSetup (field, robot model, the kicking team's config,
//           the world's kick model, seed) and per run the ball's lateral
//           offset from the body axis.
// PROVIDES: per kick, where the ball went; per offset, the share of kicks
//           that moved the ball forward over kSuccessDistanceM within
//           kSuccessAngleRad of the aim (the body's heading), and the mean
//           distance and direction.
//
// A kick: red-1 stands at the centre spot facing the yellow goal in its
// team's stance for settle_s; the ball is put touching its chest (its
// centre radius + gap ahead of the body's front, gap uniform in
// [0, max_gap_mm]) at the offset plus a uniform jitter of +-jitter_mm; the
// robot plays walk type 2 (the kick's poses, robot/motion/pwalk/kick.h)
// through the brain's motion stage (robot/motion/pwalk_motion.h), as a
// scripted robot whose commands go through the wire's values, then stands;
// the ball is measured after measure_s. Kick k of a run uses the world seed
// kick_eval_seed(seed, offset index, k), so a kick depends only on those
// and the setup. Deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/field/field_model.h"
#include "worldsim/physics/world.h"

namespace legged::eval {

constexpr double kSuccessDistanceM = 1.0;
constexpr double kSuccessAngleRad = 15.0 * 3.14159265358979323846 / 180.0;

struct KickEvalSetup {
  FieldModel field;
  RobotModel robot;
  TeamConfig team;                // its walk (stance) and motion stage
  worldsim::PhysicsDef physics;   // kick_model decides how the ball is kicked
  uint64_t seed = 1;
  int kicks = 200;                // per offset
  double settle_s = 0.6;          // standing before the kick
  double measure_s = 2.5;         // from the kick's start to the measurement
  double max_gap_mm = 5.0;
  double jitter_mm = 3.0;
};

struct KickOutcome {
  double distance_m = 0.0;   // forward displacement along the aim
  double angle_rad = 0.0;    // of the displacement, from the aim
  bool success = false;
};

struct KickOffsetResult {
  double offset_mm = 0.0;
  std::vector<KickOutcome> kicks;
  int successes = 0;
  double rate() const { return kicks.empty() ? 0.0 : static_cast<double>(successes) / kicks.size(); }
  double mean_distance_m = 0.0;
  double mean_abs_angle_deg = 0.0;
  // Non-empty: the engine refused a frame or command; the figures are not valid.
  std::string error;
};

uint64_t kick_eval_seed(uint64_t seed, int offset_index, int kick);

KickOffsetResult run_kicks(const KickEvalSetup& setup, double offset_mm, int offset_index);

}  // namespace legged::eval
