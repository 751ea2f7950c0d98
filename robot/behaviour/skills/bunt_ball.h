// BuntBall (seed 7.4): run straight at the ball and knock it with the head,
// fast rather than precise.
//
// REQUIRES: the ball and the aim point (usually the target goal), body
//           frame; the head readings (for TrackBall); the SkillContext.
// PROVIDES: a WalkCommand: forward at full speed (times the cosine of the
//           ball's bearing, so a ball to the side is turned to first), the
//           turn at the ball's bearing, and a sideways component against
//           the aim's bearing, params.bunt_side_gain x max left per
//           quarter turn of aim bearing (aim 45 degrees to the right: a
//           little left; this also circles the robot behind the ball as it
//           comes in). The head tracks the ball over its full range. Pure.
#pragma once

#include "common/core/geometry.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"

namespace legged::robot::skills {

WalkCommand bunt_ball(const Vec2& ball_m, const Vec2& aim_m, const SkillSensors& sensors, const SkillContext& ctx);

// TrackBall's head for ball_m written into cmd.
void add_track_ball(const Vec2& ball_m, const SkillSensors& sensors, const SkillContext& ctx, WalkCommand* cmd);

}  // namespace legged::robot::skills
