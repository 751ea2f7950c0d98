// The simple behaviour, the baseline team: find the ball, get behind it
// relative to the target goal and push it there. The seed's forward and
// goalie strategies (chapter 8) sit behind the same decide() shape.
//
// REQUIRES: the WorldState of this tick (robot/localisation/world_model.h),
//           the GameState and the tick. Parameters: SimpleBehaviourDef
//           (behind_ball_m, aligned_rad, search_turn_fraction, ball_memory_s)
//           and TeamWalkDef (walk type, step period, per-step maxima);
//           the head limits of the RobotModel.
// PROVIDES: a WalkCommand (SI per step; forward and left inside the ellipse
//           of the per-step maxima, turn within its maximum; head angles
//           absolute, clamped to the head limits) and the skill name:
//   - "stand":    not PLAYING, paused, or this robot penalized: zero walk,
//                 head level and centred.
//   - "push":     the ball is seen or remembered (younger than ball_memory_s)
//                 and the target goal's bearing is within aligned_rad of the
//                 ball's: walk at the ball at full forward speed (scaled by
//                 the cosine of the ball bearing, so a ball to the side is
//                 turned to first), turning toward it.
//   - "approach": otherwise with a ball: walk toward the point behind_ball_m
//                 behind the ball on the goal-ball line, by a waypoint beside
//                 the ball when the straight path would run into it, turning
//                 the body toward the ball.
//   - "search":   no ball: turn on the spot at search_turn_fraction of the
//                 maximum turn (toward where the ball was last seen, else
//                 left) while the head sweeps side to side (a triangle wave
//                 of the tick, period kSearchSweepTicks).
// With a ball the head tracks it: pan at its bearing from the neck, tilt at
// its centre. Pure and deterministic.
#pragma once

#include <cstdint>
#include <string>

#include "common/config/robot_model.h"
#include "robot/behaviour/simple_behaviour_def.h"
#include "robot/motion/team_walk_def.h"
#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot {

constexpr int kSearchSweepTicks = 50;
constexpr double kSearchHeadTiltRad = -0.25;

// Scales forward/left into the ellipse of the per-step maxima (keeping the
// direction) and clamps the turn.
WalkCommand clamp_to_walk_limits(WalkCommand cmd, const TeamWalkDef& walk);

class SimpleBehaviour {
 public:
  SimpleBehaviour(RobotId id, const TeamWalkDef& walk, const SimpleBehaviourDef& simple, const RobotModel& model,
                  double ball_radius_m);

  BehaviourOutput decide(const WorldState& world, const GameState& game, int64_t tick) const;

 private:
  WalkCommand base_command() const;
  void track_ball(const Vec2& ball_relative_m, WalkCommand* cmd) const;

  RobotId id_;
  TeamWalkDef walk_;
  SimpleBehaviourDef simple_;
  HeadDef head_;
  double ball_radius_m_;
};

}  // namespace legged::robot
