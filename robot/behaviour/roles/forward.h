// The Forward (seed 8.1): one skill a tick from the seed's decision list.
//
// REQUIRES: each tick the WorldState, the BehaviourInputs (game, sensors,
//           teammates' reports) and the ball call (robot/behaviour/team/
//           ball_call.h: whether this robot takes the ball); at
//           construction the robot's id, the field, the SkillContext.
// PROVIDES: BehaviourOutput (role kForward; intention kGoingForBall when
//           taking the ball, kSupporting otherwise). The decision list:
//   0. not allowed to play: "stand".
//   1. a kick or dribble under way goes on until it ends or aborts.
//   2. "forward.backup": a teammate (from its report) whose body gap is
//      under teammate_backoff_m (centre distance minus one body length),
//      unless the ball is within backoff_ignore_ball_m: step straight away
//      from it.
//   3. "forward.support": a teammate takes the ball (the call): go to the
//      support point kSupportBackM behind the ball (toward the own goal)
//      and kSupportSideM to this robot's side of it, facing the ball.
//   4. findBall ("forward.find.*") when the ball is not usable: scan the
//      head a lap (ScanForBall), turn find_turn_deg (clockwise when the
//      target goal's bearing is positive, decided once), repeat; after
//      find_turns turns walk to the seed's defensive position (50, 100)
//      (roles/field_regions.h) and spin there. A teammate's fresh ball
//      (report younger than 1 s, its ball younger than 1 s) is walked to
//      instead ("forward.find.shared").
//   5. kickBall ("forward.kick.*") when can_kick() (skills/kick_ball.h).
//   6. chargeBall when the ball is within kChargeRangeM and the robot
//      behind it: in region 6, robot-ball-goal lined up within
//      charge_line_up_deg; elsewhere the robot-to-ball direction points
//      into the opponents' side (within kChargeOpenRad of +x, team frame).
//      Dribble ("forward.dribble.*") when facing the opponents' half, the
//      ball within dribble_range_m and the ball's bearing within
//      dribble_heading_deg of the goal's; else bunt ("forward.bunt").
//   7. getBehindBall ("forward.getbehind"): target 20 cm behind the ball;
//      ball in region 1, 4 or 6: circle the shorter way (figure 12); in
//      2, 3 or 5: the way that keeps the robot off the wall (figure 13).
//   The head tracks the ball (TrackBall) except while scanning or kicking.
//   Last, with penalty_fence on and a teammate holding the own penalty
//   region (from its report, roles/penalty_fence.h), the walk is fenced out
//   of that region grown by penalty_fence_margin_m; a changed walk appends
//   "+fenced" to the skill name.
#pragma once

#include <string>

#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/behaviour/skills/dribble_ball.h"
#include "robot/behaviour/skills/kick_ball.h"
#include "robot/behaviour/skills/scan_for_ball.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/behaviour/team/ball_call.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::roles {

constexpr double kSupportBackM = 0.55;
constexpr double kSupportSideM = 0.35;
constexpr double kChargeRangeM = 0.6;
constexpr double kChargeOpenRad = 1.2;   // ~70 degrees
constexpr double kBodyLengthM = 0.24;
constexpr double kSharedBallFreshS = 1.0;

// Figure 12/13's turning: the circling direction for a ball in `region`.
// wall_dir_body: unit vector toward the nearer side wall, body frame.
int forward_circle_dir(int region, const Vec2& ball_m, const Vec2& aim_m, const Vec2& wall_dir_body,
                       double circle_radius_m);

class Forward {
 public:
  Forward(RobotId id, const FieldModel& field, const skills::SkillContext& ctx);

  BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in, const team::BallCall& call);

 private:
  // The decision list (0-7 above), before the penalty fence.
  BehaviourOutput choose(const WorldState& world, const BehaviourInputs& in, const team::BallCall& call);
  BehaviourOutput find_ball(const WorldState& world, const BehaviourInputs& in);
  bool backup(const WorldState& world, const BehaviourInputs& in, WalkCommand* cmd) const;
  bool shared_ball(const WorldState& world, const BehaviourInputs& in, Vec2* ball_body_m) const;
  BehaviourOutput charge_or_behind(const WorldState& world, const BehaviourInputs& in);
  void reset_find();

  RobotId id_;
  FieldModel field_;
  skills::SkillContext ctx_;
  skills::KickBall kick_;
  skills::DribbleBall dribble_;
  skills::ScanForBall scan_;
  // findBall's state.
  bool finding_ = false;
  int find_dir_ = -1;        // turn direction, decided once per search
  int turns_done_ = 0;
  int turn_ticks_left_ = 0;  // > 0: turning
  bool scanning_ = false;
};

}  // namespace legged::robot::roles
