// The direct walk: the body velocity a walk request asks for
// (SI per step, one half locus cycle), shared by the DDS adapter
// (worldsim/app/msg_convert) and the in-process harnesses (launch/sim) so
// both turn a robot's walk into motion the same way. Read by the world only
// with PhysicsDef::legs_move_bodies off (`worldsim --legs off`); with legs
// on (the default) the body follows the leg frames and these velocities are
// carried for logs only.
#pragma once

#include <optional>

#include "common/core/walk_type.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {

// Sets cmd's forward/left/turn velocities from a walk request. The gaits
// (the trots) move the body; the kick, head only and a walk type that is
// none (nullopt: a wire octet of no walk type) do not; a non-positive step
// period means standing.
inline void set_walk_velocity(std::optional<WalkType> walk_type, double forward_m_per_step, double left_m_per_step,
                              double turn_ccw_rad_per_step, double step_period_s, RobotCommand* cmd) {
  cmd->walk_type = walk_type;
  cmd->forward_mps = cmd->left_mps = cmd->turn_radps = 0.0;
  if (step_period_s <= 0.0 || !walk_type || !is_gait(*walk_type)) return;
  cmd->forward_mps = forward_m_per_step / step_period_s;
  cmd->left_mps = left_m_per_step / step_period_s;
  cmd->turn_radps = turn_ccw_rad_per_step / step_period_s;
}

}  // namespace legged::worldsim
