// "Calling the ball" (seed chapter 11's future work): among the Forwards of
// a team, the one best placed takes the ball, the others support.
//
// REQUIRES: this robot's own estimate (its id, field-frame pose, ball and
//           ball age from its world model), the tick, the teammates'
//           reports (BehaviourInputs::teammates, already filtered to the own
//           team by teamcomm), the team's walk limits and BehaviourDef
//           (call_hysteresis_s), whether this robot took the ball last
//           tick.
// PROVIDES: call_ball(): whether this robot takes the ball, and which
//           player does. The estimate for every Forward (goalies and
//           reports older than kReportStaleTicks are left out) is
//           estimate_time_to_ball_s() from its own pose and ball, with
//           +infinity for a robot whose ball is older than kBallStaleS; a
//           robot that already takes the ball (this one last tick, or a
//           teammate whose report says kGoingForBall) counts
//           call_hysteresis_s less, so the call does not flap. Least time
//           wins, ties to the lower player number. With no usable report
//           this robot takes the ball. Pure.
#pragma once

#include <vector>

#include "robot/behaviour/behaviour_def.h"
#include "robot/motion/team_walk_def.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "teamcomm/team_report.h"

namespace legged::robot::team {

constexpr int kReportStaleTicks = 25;  // 1 s

// Whether report r is usable at `tick` by robot `self`: from a teammate
// (same team, another player), at most kReportStaleTicks old and not from
// a later tick. Every use of teammates' reports filters with this.
bool fresh_teammate_report(const teamcomm::TeamReport& r, RobotId self, int64_t tick);
constexpr double kBallStaleS = 2.0;

// Seconds to walk from pose to ball: the straight distance at the
// maximum forward speed plus the turn to face it at the maximum turn rate.
double estimate_time_to_ball_s(const Pose2D& pose, const Vec2& ball_m, const TeamWalkDef& walk);

struct OwnEstimate {
  RobotId id;
  Pose2D pose;  // field frame
  bool ball_known = false;
  Vec2 ball_m;  // field frame
  double ball_age_s = 1e9;
};

struct BallCall {
  bool mine = true;
  int taker_player = 0;
};

BallCall call_ball(const OwnEstimate& self, int64_t tick, const std::vector<teamcomm::TeamReport>& teammates,
                   bool was_taking, const TeamWalkDef& walk, const BehaviourDef& params);

}  // namespace legged::robot::team
