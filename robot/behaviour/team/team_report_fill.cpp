#include "robot/behaviour/team/team_report_fill.h"

namespace legged::robot::team {

teamcomm::TeamReport make_team_report(RobotId id, int64_t tick, const WorldState& world, const Belief& belief,
                                      teamcomm::Role role, teamcomm::Intention intention) {
  teamcomm::TeamReport r;
  r.sender = id;
  r.tick = tick;
  r.pose = belief.pose;
  r.pose_confidence = belief.pose_confidence;
  r.ball_known = belief.ball_known;
  r.ball_m = belief.ball_m;
  r.ball_confidence = belief.ball_confidence;
  r.ball_age_s = world.ball.known ? world.ball.age_s : 0.0;
  r.role = role;
  r.intention = intention;
  return r;
}

}  // namespace legged::robot::team
