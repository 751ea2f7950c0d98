// LocalisedWorldModel: Localiser + BallModel + ObstacleModel behind the
// WorldModel interface (contract in localised_world_model.h).
#include "robot/localisation/localised_world_model.h"

#include <algorithm>
#include <cmath>

#include "common/core/rng.h"
#include "common/field/kickoff.h"
#include "robot/localisation/mcl/mcl_localiser.h"
#include "robot/localisation/percepts_adapter.h"
#include "robot/localisation/seed/seed_localiser.h"

namespace legged::robot {

namespace loc = localisation;

LocalisedWorldModel::LocalisedWorldModel(RobotId id, const FieldModel& field, const LocalisationDef& def, uint64_t seed,
                                         double tick_s)
    : id_(id), field_(field), def_(def), seed_(seed), tick_s_(tick_s) {}

void LocalisedWorldModel::make_localiser(bool attacks_yellow) {
  const loc::TeamLandmarks landmarks = loc::make_team_landmarks(field_, attacks_yellow);
  if (def_.method == LocalisationMethod::kMcl) {
    loc::MclParams params;
    params.num_particles = std::max(1, def_.mcl_particles);
    // A fresh stream per localiser made (a side change makes a new one), all
    // derived from the robot's seed.
    RngStream rng(seed_ ^ (0x9E3779B97F4A7C15ULL * static_cast<uint64_t>(localisers_made_)),
                  kLocalisationStreamBase + id_.wire());
    localiser_ = std::make_unique<loc::MclLocaliser>(landmarks, params, rng);
  } else {
    localiser_ = std::make_unique<loc::SeedLocaliser>(
        landmarks, def_.seed_improvements ? loc::SeedLocaliserParams() : loc::SeedLocaliserParams::seed_only());
  }
  ++localisers_made_;
  state_.attacks_yellow = attacks_yellow;
  ball_model_ = loc::BallModel(def_.seed_improvements ? loc::BallModelParams() : loc::BallModelParams::seed_only());
  obstacle_model_.clear();
}

void LocalisedWorldModel::update(const Percepts& percepts, const Odometry& last_tick_odometry, const GameState& game,
                                 int64_t tick) {
  const TeamGameState& team = game.team(id_.team);
  state_.tick = tick;
  if (!localiser_ || team.attacks_yellow != state_.attacks_yellow) make_localiser(team.attacks_yellow);
  const bool attacks_yellow = state_.attacks_yellow;

  // Pose: placed at kick-off, localised otherwise.
  const bool placing = game.state == PlayState::kReady || game.state == PlayState::kSet;
  if (!initialised_ && !placing && start_unplaced_) {
    localiser_->reset_unknown();
    initialised_ = true;
  } else if (placing || !initialised_) {
    const Pose2D kickoff = kickoff_pose(field_, id_, attacks_yellow, game.kickoff_team == id_.team);
    localiser_->reset(loc::convert_field_team(kickoff, attacks_yellow));
    initialised_ = true;
  } else {
    localiser_->odometry(last_tick_odometry.dx_m, last_tick_odometry.dy_m, last_tick_odometry.dheading_rad);
    localiser_->observe(loc::landmarks_from_percepts(percepts, attacks_yellow));
  }
  const loc::RobotPoseEstimate estimate = localiser_->estimate();
  state_.pose = loc::convert_field_team(estimate.pose(), attacks_yellow);
  state_.pose_confidence = std::clamp(estimate.confidence, 0.0, 1000.0);

  // Ball: the seed's model, forgotten when the referee re-places the ball.
  BallBelief& ball = state_.ball;
  if (game.state == PlayState::kReady && last_play_state_ != PlayState::kReady) {
    ball = BallBelief();
    ball_model_.forget();
  }
  last_play_state_ = game.state;
  ball_model_.update(placing ? std::nullopt : loc::ball_from_percepts(percepts), estimate);
  ball.seen_now = percepts.ball.seen;
  if (percepts.ball.seen) {
    ball.last_sighting = percepts.ball;
    ball.last_seen_tick = tick;
  }
  ball.known = ball_model_.known() || percepts.ball.seen;
  if (ball_model_.known()) ball.field_m = loc::convert_field_team(ball_model_.position_m(), attacks_yellow);
  if (percepts.ball.seen) {
    ball.relative_m = percepts.ball.position_m;
    if (!ball_model_.known()) ball.field_m = state_.pose.to_parent(ball.relative_m);
  } else if (ball.known) {
    ball.relative_m = state_.pose.to_relative(ball.field_m);
  }
  if (ball.known) {
    ball.age_s = static_cast<double>(tick - ball.last_seen_tick) * tick_s_;
    ball.confidence = ball_model_.confidence();
  } else {
    ball.age_s = 1e9;
    ball.confidence = 0.0;
  }

  // Obstacles: this tick's recognised robots (seed 9.2.4), then as the
  // model holds them (observe_obstacle feeds it too).
  if (!placing) {
    for (const loc::ObstacleSighting& o : loc::obstacles_from_percepts(percepts)) {
      obstacle_model_.observe(o, estimate.pose());
    }
  }
  for (int i = 0; i < 2; ++i) {
    const loc::ObstacleEstimate& o = obstacle_model_.obstacle(static_cast<loc::ObstacleId>(i));
    ObstacleBelief& b = state_.obstacles[i];
    b.known = o.known;
    b.observations = o.observations;
    if (o.known) b.field_m = loc::convert_field_team(o.position_m, attacks_yellow);
  }

  derive_from_pose(field_, percepts, &state_);
}

void LocalisedWorldModel::observe_obstacle(loc::ObstacleId obstacle, double distance_m, double bearing_rad) {
  if (!localiser_) return;
  obstacle_model_.observe(obstacle, distance_m, bearing_rad, localiser_->estimate().pose());
  const loc::ObstacleEstimate& o = obstacle_model_.obstacle(obstacle);
  ObstacleBelief& b = state_.obstacles[static_cast<int>(obstacle)];
  b.known = o.known;
  b.observations = o.observations;
  b.field_m = loc::convert_field_team(o.position_m, state_.attacks_yellow);
  b.relative_m = state_.pose.to_relative(b.field_m);
}

std::unique_ptr<WorldModel> make_world_model(RobotId id, const FieldModel& field, const LocalisationDef& def,
                                             uint64_t seed, double tick_s) {
  if (def.method == LocalisationMethod::kDeadReckoning) {
    return std::make_unique<DeadReckoningWorldModel>(id, field, tick_s);
  }
  return std::make_unique<LocalisedWorldModel>(id, field, def, seed, tick_s);
}

}  // namespace legged::robot
