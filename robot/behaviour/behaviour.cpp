#include "robot/behaviour/behaviour.h"

#include "robot/behaviour/seed_behaviour.h"
#include "robot/behaviour/simple_behaviour.h"

namespace legged::robot {
namespace {

// SimpleBehaviour behind the Behaviour seam.
class SimpleAdapter : public Behaviour {
 public:
  SimpleAdapter(RobotId id, const TeamConfig& team, const RobotModel& model, double ball_radius_m)
      : simple_(id, team.walk, team.simple, model, ball_radius_m) {}
  BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in) override {
    BehaviourOutput out = simple_.decide(world, in.game, in.tick);
    out.intention = goes_for_ball(out.skill) ? teamcomm::Intention::kGoingForBall : teamcomm::Intention::kNone;
    return out;
  }

 private:
  SimpleBehaviour simple_;
};

}  // namespace

std::unique_ptr<Behaviour> make_behaviour(RobotId id, const TeamConfig& team, const RobotModel& model,
                                          const FieldModel& field) {
  if (team.behaviour.kind == BehaviourKind::kSeed) return std::make_unique<SeedBehaviour>(id, team.walk, team.behaviour, model, field);
  return std::make_unique<SimpleAdapter>(id, team, model, field.def().ball_diameter_m / 2.0);
}

}  // namespace legged::robot
