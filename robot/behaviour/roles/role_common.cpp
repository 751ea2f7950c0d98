#include "robot/behaviour/roles/role_common.h"

namespace legged::robot::roles {

bool may_play(RobotId id, const GameState& game) {
  const TeamGameState& team = game.team(id.team);
  const bool penalized = id.player >= 1 && id.player <= kPlayersPerTeam && team.penalized[id.player - 1];
  return game.state == PlayState::kPlaying && !game.paused && !penalized;
}

skills::SkillSensors sensors_of(const BehaviourInputs& in) {
  skills::SkillSensors s;
  s.mouth_load = in.mouth_load;
  s.chin_switch = in.chin_switch;
  s.head_tilt_rad = in.joints.head_tilt_rad;
  s.head_pan_rad = in.joints.head_pan_rad;
  return s;
}

bool ball_usable(const WorldState& world) { return world.ball.known && world.ball.age_s < kBallMemoryS; }

Vec2 team_to_body(const WorldState& world, const Vec2& team_m) { return world.pose_team.to_relative(team_m); }

BehaviourOutput stand(const skills::SkillContext& ctx, teamcomm::Role role) {
  BehaviourOutput out;
  out.walk = ctx.base_command();
  out.skill = Skill::kStand;
  out.role = role;
  return out;
}

}  // namespace legged::robot::roles
