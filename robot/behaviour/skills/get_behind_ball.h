// GetBehindBall (seed 7.1, figure 10 as the text describes it): drive the
// robot behind the ball, deciding only the next step.
//
// REQUIRES: the ball and the aim point (where the ball should go, usually
//           the target goal), both relative to the robot (body frame); the
//           distance of the target point behind the ball; the circling
//           radius; the side to circle on (the strategy decides: +1 the
//           robot goes round the ball counter-clockwise seen from above, -1
//           clockwise); the SkillContext (walk limits).
// PROVIDES: a WalkCommand (legs only; the caller adds the head):
//   - target point T: behind_m behind the ball on the aim-ball line;
//   - circling point C: on the circle of circle_radius_m about the ball, a
//     kCircleLeadRad further round (in the chosen direction) than the
//     robot is now, deflecting the path round the ball;
//   - the robot walks (forward/left) at full speed toward whichever of T
//     and C is closer, slowing within one step of T, while the turn points
//     the body at the ball. When T is closer it is taken even if C would be
//     too; so a robot already behind the ball goes straight to T.
// Pure: no state; it is re-evaluated every tick.
#pragma once

#include "common/core/geometry.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/walk_command.h"

namespace legged::robot::skills {

constexpr double kCircleLeadRad = 1.0;  // ~57 degrees round the ball per re-evaluation

struct GetBehindBallPlan {
  Vec2 target_point_m;   // body frame
  Vec2 circling_point_m; // body frame
  bool to_target = true; // heading for T (else C)
};

GetBehindBallPlan plan_get_behind_ball(const Vec2& ball_m, const Vec2& aim_m, double behind_m,
                                       double circle_radius_m, int circle_dir);

WalkCommand get_behind_ball(const Vec2& ball_m, const Vec2& aim_m, double behind_m, double circle_radius_m,
                            int circle_dir, const SkillContext& ctx);

// The side of the aim-ball line the robot is on, as a circling direction:
// the one that reaches T the short way (figure 12).
int shortest_circle_dir(const Vec2& ball_m, const Vec2& aim_m);

}  // namespace legged::robot::skills
