// What the seed's roles (Forward, Goalie) share: whether the robot may play
// this tick, the sensors skills read, whether the world model's ball is
// fresh enough to act on, and a standing command.
#pragma once

#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::roles {

// A ball unseen longer than this is not acted on (the search starts).
constexpr double kBallMemoryS = 1.5;

// PLAYING, not paused, and this robot not penalised.
bool may_play(RobotId id, const GameState& game);

skills::SkillSensors sensors_of(const BehaviourInputs& in);

bool ball_usable(const WorldState& world);

// A team-frame point relative to the robot (body frame).
Vec2 team_to_body(const WorldState& world, const Vec2& team_m);

// Zero walk, head level: "stand".
BehaviourOutput stand(const skills::SkillContext& ctx, teamcomm::Role role);

}  // namespace legged::robot::roles
