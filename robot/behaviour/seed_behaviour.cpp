#include "robot/behaviour/seed_behaviour.h"

#include "robot/behaviour/team/ball_call.h"

namespace legged::robot {

skills::SkillContext make_skill_context(const TeamWalkDef& walk, const BehaviourDef& params, const RobotModel& model,
                                        const FieldModel& field) {
  skills::SkillContext ctx;
  ctx.walk = walk;
  ctx.head = model.head;
  ctx.params = params;
  ctx.ball_radius_m = field.def().ball_diameter_m / 2.0;
  ctx.body_half_length_m = model.body.length_m / 2.0;
  return ctx;
}

SeedBehaviour::SeedBehaviour(RobotId id, const TeamWalkDef& walk, const BehaviourDef& params, const RobotModel& model,
                             const FieldModel& field)
    : id_(id),
      ctx_(make_skill_context(walk, params, model, field)),
      forward_(id, field, ctx_),
      goalie_(id, field, ctx_) {}

BehaviourOutput SeedBehaviour::decide(const WorldState& world, const BehaviourInputs& in) {
  if (id_.player == 1) return goalie_.decide(world, in);
  team::BallCall call;
  call.taker_player = id_.player;
  if (ctx_.params.call_ball) {
    team::OwnEstimate self;
    self.id = id_;
    self.pose = world.pose;
    self.ball_known = world.ball.known;
    self.ball_m = world.ball.field_m;
    self.ball_age_s = world.ball.age_s;
    call = team::call_ball(self, in.tick, in.teammates, taking_ball_, ctx_.walk, ctx_.params);
  }
  BehaviourOutput out = forward_.decide(world, in, call);
  taking_ball_ = out.intention == teamcomm::Intention::kGoingForBall;
  return out;
}

}  // namespace legged::robot
