// The behaviour stage's seam (DESIGN section 3): what RobotBrain asks of a
// behaviour each tick, whichever one the team config names.
//
// REQUIRES: the WorldState of this tick (robot/localisation/world_model.h)
//           and the tick's BehaviourInputs (GameState, the non-camera sensors:
//           IR, chin switch, mouth load, joints; the teammates' reports).
//           Never ground truth.
// PROVIDES: BehaviourOutput: the WalkCommand for PWalk, the Skill (skill.h)
//           and its label for monitors, and the role and intention this
//           robot tells its teammates.
// make_behaviour picks TeamConfig::behaviour.kind: "seed" (SeedBehaviour:
// player 1 Goalie, players 2-3 Forwards, seed chapter 8) or "simple" (the
// SimpleBehaviour, the baseline). Deterministic: no wall clock,
// no randomness.
#pragma once

#include <memory>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/core/sensor_inputs.h"
#include "robot/core/walk_command.h"
#include "robot/localisation/world_model.h"

namespace legged::robot {

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in) = 0;
};

std::unique_ptr<Behaviour> make_behaviour(RobotId id, const TeamConfig& team, const RobotModel& model,
                                          const FieldModel& field);

}  // namespace legged::robot
