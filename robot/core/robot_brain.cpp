// RobotBrain: perceive -> world model -> behaviour -> motion, one tick at a
// time (contract in robot_brain.h). The percepts the world model sees can lag
// by TeamConfig::simple.reaction_ticks ticks (a team that reacts late); the
// odometry and the game state are never delayed. The world model is the one
// TeamConfig::localisation names (dead reckoning, the seed's method or MCL).
#include "robot/core/robot_brain.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "common/core/rng.h"
#include "robot/behaviour/simple_behaviour.h"
#include "robot/localisation/localised_world_model.h"
#include "robot/motion/motion.h"
#include "robot/motion/pwalk_motion.h"
#include "robot/perception/perceive.h"

namespace legged::robot {

struct RobotBrain::Impl {
  Impl(RobotId id_in, const TeamConfig& team_in, const RobotModel& model_in, const FieldModel& field_in,
       uint64_t seed, MotionStage motion)
      : id(id_in),
        team(team_in),
        model(model_in),
        field(field_in),
        world(make_world_model(id_in, field_in, team_in.localisation, seed, kTickS)),
        behaviour(id_in, team_in, model_in, field_in.def().ball_diameter_m / 2.0),
        rng(seed, RngEntity::kRobotBase, id_in.wire()),
        reaction_ticks(static_cast<size_t>(std::max(0.0, std::round(team_in.simple.reaction_ticks)))) {
    if (motion == MotionStage::kPWalk) pwalk = std::make_unique<PWalkMotion>(model_in, team_in);
  }

  RobotId id;
  TeamConfig team;
  RobotModel model;
  FieldModel field;
  std::unique_ptr<WorldModel> world;  // chosen by TeamConfig::localisation
  SimpleBehaviour behaviour;
  RngStream rng;  // reserved for stochastic behaviour; not drawn from yet
  size_t reaction_ticks;
  std::deque<Percepts> pending;  // percepts waiting out the reaction delay
  Odometry last_odometry;
  std::unique_ptr<PWalkMotion> pwalk;  // null: the thin stage
};

RobotBrain::RobotBrain(RobotId id, const TeamConfig& team, const RobotModel& model, const FieldModel& field,
                       uint64_t seed, MotionStage motion)
    : impl_(std::make_unique<Impl>(id, team, model, field, seed, motion)) {}

RobotBrain::~RobotBrain() = default;

RobotOutputs RobotBrain::step(const RobotInputs& in) {
  Impl& s = *impl_;
  s.pending.push_back(perceive(in.blobs, in.joints, s.model, s.field));
  // Until the delay line has filled, the robot has seen nothing yet.
  Percepts percepts;
  if (s.pending.size() > s.reaction_ticks) {
    percepts = std::move(s.pending.front());
    s.pending.pop_front();
  }
  s.world->update(percepts, s.last_odometry, in.game, in.tick);
  const BehaviourOutput decision = s.behaviour.decide(s.world->state(), in.game, in.tick);
  const MotionOutput motion =
      s.pwalk ? s.pwalk->step(decision.walk) : run_motion(decision.walk, in.joints, s.model, s.team);
  s.last_odometry = motion.odometry;

  RobotOutputs out;
  out.frames = motion.frames;
  out.walk = decision.walk;
  out.odometry = motion.odometry;
  out.belief = s.world->belief();
  out.skill = decision.skill;
  return out;
}

}  // namespace legged::robot
