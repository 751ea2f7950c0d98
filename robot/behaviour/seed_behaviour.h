// The seed's team behaviour (chapter 8): player 1 plays the Goalie, players
// 2 and 3 the Forward; the Forwards call the ball between them from their
// teammates' reports (team/ball_call.h).
//
// REQUIRES: the robot's id, its TeamConfig (walk limits, behaviour
//           parameters), the RobotModel (head, body), the FieldModel; each
//           tick the WorldState and the BehaviourInputs.
// PROVIDES: Behaviour::decide(): the role's BehaviourOutput. With no
//           teammates' reports (teamcomm off) every Forward takes the ball
//           and the behaviour plays as the seed's did in 2000.
#pragma once

#include "common/field/field_model.h"
#include "robot/behaviour/behaviour.h"
#include "robot/behaviour/roles/forward.h"
#include "robot/behaviour/roles/goalie.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"

namespace legged::robot {

skills::SkillContext make_skill_context(const TeamWalkDef& walk, const BehaviourDef& params, const RobotModel& model,
                                        const FieldModel& field);

class SeedBehaviour : public Behaviour {
 public:
  SeedBehaviour(RobotId id, const TeamWalkDef& walk, const BehaviourDef& params, const RobotModel& model,
                const FieldModel& field);

  BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in) override;

 private:
  RobotId id_;
  skills::SkillContext ctx_;
  roles::Forward forward_;
  roles::Goalie goalie_;
  bool taking_ball_ = false;
};

}  // namespace legged::robot
