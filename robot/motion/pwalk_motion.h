// The PWalk motion stage: the behaviour's WalkCommand driven through the
// parameterised walk (seed section 6.2, appendix "ParaWalk Documentation"),
// with the same inputs and output as the thin stage (motion.h).
//
// REQUIRES: one WalkCommand per 40 ms tick (SI per step), the team's walk
//           section (walk type table and PG) and the robot model (head
//           limits). The joint readings are not needed: PWalk tracks the
//           pose it commanded, as on the robot.
// PROVIDES: MotionOutput: the 5 effector frames PWalk produced for the tick
//           (12 leg joints + head + mouth) and PWalk's odometry for it.
//
// CONVERSION (to_para_walk):
//   - walk type: as given (WalkType: one vocabulary for behaviour and PWalk).
//   - stance (hF, hB, hdF, hdB, ffO, fsO, bfO, bsO) from the team's walk
//     profile (TeamWalkDef::profile) for its walk type, otherwise from the
//     walk type's table (default_params); PG from TeamWalkDef::pg, rounded
//     to a multiple of 5 in [5, 500].
//   - odometry calibration per walk type from RobotModel (robot.yaml
//     odometry_calibration), the profile's replacing its walk type's.
//   - per-step motion: metres -> cm, radians -> degrees. A command whose
//     step_period_s differs from PG x 8 ms keeps its velocity: the per-step
//     amounts are rescaled to PWalk's step. Each is then clamped to
//     validate()'s range (forward +-10 cm, left +-8 cm, turn +-60 deg).
//   - head: type 0 none, 1 relative, 2 absolute (the seed's hType);
//     radians -> degrees; mouth in degrees (absolute).
// Deterministic; no allocation after construction.
#pragma once

#include "common/config/robot_model.h"
#include "robot/motion/team_walk_def.h"
#include "robot/core/walk_command.h"
#include "robot/motion/motion.h"
#include "robot/motion/pwalk/pwalk.h"

namespace legged::robot {

// The PWalk request a WalkCommand stands for (see CONVERSION above).
pwalk::ParaWalkParams to_para_walk(const WalkCommand& cmd, const TeamWalkDef& walk);

class PWalkMotion {
 public:
  PWalkMotion(const RobotModel& model, const TeamWalkDef& walk);

  // One tick: requests the command's walk and returns PWalk's 5 frames and
  // odometry. A request PWalk refuses leaves the previous one in force.
  MotionOutput step(const WalkCommand& cmd);

  const pwalk::PWalk& pwalk() const { return pwalk_; }

 private:
  TeamWalkDef walk_;
  pwalk::PWalk pwalk_;
};

}  // namespace legged::robot
