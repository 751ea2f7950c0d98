#include "robot/behaviour/team/ball_call.h"

#include <cmath>
#include <limits>

namespace legged::robot::team {

double estimate_time_to_ball_s(const Pose2D& pose, const Vec2& ball_m, const TeamWalkDef& walk) {
  const double step_s = walk.step_period_s();
  const double speed_mps = walk.max_forward_m_per_step / step_s;
  const double turn_radps = walk.max_turn_rad_per_step / step_s;
  const Vec2 rel = pose.to_relative(ball_m);
  const double walk_s = speed_mps > 0.0 ? rel.norm() / speed_mps : std::numeric_limits<double>::infinity();
  const double turn_s = turn_radps > 0.0 ? std::abs(rel.angle_rad()) / turn_radps : 0.0;
  return walk_s + turn_s;
}

bool fresh_teammate_report(const teamcomm::TeamReport& r, RobotId self, int64_t tick) {
  return r.sender.team == self.team && r.sender.player != self.player && tick - r.tick <= kReportStaleTicks &&
         r.tick <= tick;
}

BallCall call_ball(const OwnEstimate& self, int64_t tick, const std::vector<teamcomm::TeamReport>& teammates,
                   bool was_taking, const TeamWalkDef& walk, const BehaviourDef& params) {
  const double inf = std::numeric_limits<double>::infinity();
  BallCall call;
  call.taker_player = self.id.player;
  double best = inf;
  if (self.ball_known && self.ball_age_s < kBallStaleS) {
    best = estimate_time_to_ball_s(self.pose, self.ball_m, walk) - (was_taking ? params.call_hysteresis_s : 0.0);
  }
  for (const teamcomm::TeamReport& r : teammates) {
    if (!fresh_teammate_report(r, self.id, tick) || r.role != teamcomm::Role::kForward) continue;
    if (!r.ball_known || r.ball_age_s >= kBallStaleS) continue;
    const double t = estimate_time_to_ball_s(r.pose, r.ball_m, walk) -
                     (r.intention == teamcomm::Intention::kGoingForBall ? params.call_hysteresis_s : 0.0);
    if (t < best || (t == best && r.sender.player < call.taker_player)) {
      best = t;
      call.taker_player = r.sender.player;
    }
  }
  call.mine = call.taker_player == self.id.player;
  return call;
}

}  // namespace legged::robot::team
