#include "robot/localisation/world_model.h"

#include <cmath>

#include "common/field/kickoff.h"
#include "robot/localisation/localiser.h"

namespace legged::robot {

Belief WorldModel::belief() const {
  const WorldState& s = state();
  Belief b;
  b.pose = s.pose;
  b.pose_confidence = s.pose_confidence;
  b.ball_known = s.ball.known;
  b.ball_m = s.ball.field_m;
  b.ball_confidence = s.ball.confidence;
  return b;
}

void derive_from_pose(const FieldModel& field, const Percepts& percepts, WorldState* state) {
  WorldState& s = *state;
  const bool attacks_yellow = s.attacks_yellow;
  s.pose_team = localisation::convert_field_team(s.pose, attacks_yellow);
  s.ball_team_m = localisation::convert_field_team(s.ball.field_m, attacks_yellow);
  for (size_t i = 0; i < s.beacons.size(); ++i) {
    BeaconBelief& b = s.beacons[i];
    b.relative_m = s.pose.to_relative(field.beacons()[i].position_m);
    b.seen_now = false;
  }
  for (const BeaconPercept& p : percepts.beacons) {
    if (p.object.seen && p.beacon_index >= 0 && p.beacon_index < static_cast<int>(s.beacons.size())) {
      s.beacons[p.beacon_index].seen_now = true;
    }
  }
  for (ObstacleBelief& o : s.obstacles) {
    if (o.known) o.relative_m = s.pose.to_relative(o.field_m);
  }
  auto goal_belief = [&](bool yellow) {
    const ObjectPercept& seen = yellow ? percepts.yellow_goal : percepts.blue_goal;
    GoalBelief g;
    g.seen_now = seen.seen;
    g.relative_m = seen.seen ? seen.position_m
                             : s.pose.to_relative(field.goal_centre_m(yellow ? GoalColour::kYellow : GoalColour::kBlue));
    return g;
  };
  s.target_goal = goal_belief(attacks_yellow);
  s.own_goal = goal_belief(!attacks_yellow);
}

DeadReckoningWorldModel::DeadReckoningWorldModel(RobotId id, const FieldModel& field, double tick_s)
    : id_(id), field_(field), tick_s_(tick_s) {}

void DeadReckoningWorldModel::update(const Percepts& percepts, const Odometry& last_tick_odometry,
                                     const GameState& game, int64_t tick) {
  const TeamGameState& team = game.team(id_.team);
  state_.tick = tick;
  state_.attacks_yellow = team.attacks_yellow;

  // Pose: placed at kick-off, dead-reckoned otherwise.
  const bool placing = game.state == PlayState::kReady || game.state == PlayState::kSet;
  if (placing || !initialised_) {
    state_.pose = kickoff_pose(field_, id_, team.attacks_yellow, game.kickoff_team == id_.team);
    travelled_m_ = turned_rad_ = 0.0;
    initialised_ = true;
  } else {
    state_.pose = state_.pose.moved_by(last_tick_odometry.dx_m, last_tick_odometry.dy_m,
                                       last_tick_odometry.dheading_rad);
    travelled_m_ += std::hypot(last_tick_odometry.dx_m, last_tick_odometry.dy_m);
    turned_rad_ += std::abs(last_tick_odometry.dheading_rad);
  }
  state_.pose_confidence = 1000.0 * std::exp(-(travelled_m_ + 0.2 * turned_rad_) / 2.0);

  // Ball: forgotten when the referee re-places it, kept as a field point.
  BallBelief& ball = state_.ball;
  if (game.state == PlayState::kReady && last_play_state_ != PlayState::kReady) ball = BallBelief();
  last_play_state_ = game.state;
  ball.seen_now = percepts.ball.seen;
  if (percepts.ball.seen) {
    ball.known = true;
    ball.last_sighting = percepts.ball;
    ball.last_seen_tick = tick;
    ball.relative_m = percepts.ball.position_m;
    ball.field_m = state_.pose.to_parent(ball.relative_m);
  } else if (ball.known) {
    ball.relative_m = state_.pose.to_relative(ball.field_m);
  }
  if (ball.known) {
    ball.age_s = static_cast<double>(tick - ball.last_seen_tick) * tick_s_;
    ball.confidence = ball.last_sighting.confidence * std::exp(-ball.age_s / 2.0);
  } else {
    ball.age_s = 1e9;
    ball.confidence = 0.0;
  }

  derive_from_pose(field_, percepts, &state_);
}

}  // namespace legged::robot
