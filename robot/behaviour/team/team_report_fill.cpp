#include "robot/behaviour/team/team_report_fill.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::team {

Vec2 clamp_ball_to_field(const Vec2& ball_m, const FieldModel& field) {
  const FieldDef& d = field.def();
  Vec2 b{ball_m.x, std::clamp(ball_m.y, -field.half_width_m(), field.half_width_m())};
  const bool in_mouth = std::abs(b.y) <= d.goal_width_m / 2.0;
  const double max_x = field.half_length_m() + (in_mouth ? d.goal_depth_m : 0.0);
  b.x = std::clamp(b.x, -max_x, max_x);
  return b;
}

teamcomm::TeamReport make_team_report(RobotId id, int64_t tick, const WorldState& world, const Belief& belief,
                                      teamcomm::Role role, teamcomm::Intention intention, const FieldModel& field) {
  teamcomm::TeamReport r;
  r.sender = id;
  r.tick = tick;
  r.pose = belief.pose;
  r.pose_confidence = belief.pose_confidence;
  // A belief beyond the walls came through a wrong pose: told as unknown
  // rather than as a plausible wrong ball; one just outside is clamped.
  const Vec2 on_field = clamp_ball_to_field(belief.ball_m, field);
  r.ball_known = belief.ball_known && (on_field - belief.ball_m).norm() <= kBallOutsideToleranceM;
  r.ball_m = r.ball_known ? on_field : belief.ball_m;
  r.ball_confidence = belief.ball_confidence;
  r.ball_age_s = world.ball.known ? world.ball.age_s : 0.0;
  r.role = role;
  r.intention = intention;
  return r;
}

}  // namespace legged::robot::team
