#include "robot/behaviour/skills/skill_context.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/simple_behaviour.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::skills {

WalkCommand SkillContext::base_command() const {
  WalkCommand cmd;
  cmd.walk_type = walk.walk_type;
  cmd.step_period_s = walk.step_period_s();
  cmd.head_type = HeadType::kAbsolute;
  cmd.head_tilt_rad = std::clamp(0.0, head.tilt_min_rad, head.tilt_max_rad);
  return cmd;
}

WalkCommand SkillContext::limit(WalkCommand cmd) const {
  cmd = clamp_to_walk_limits(cmd, walk);
  if (cmd.head_type == HeadType::kAbsolute) {
    cmd.head_tilt_rad = std::clamp(cmd.head_tilt_rad, head.tilt_min_rad, head.tilt_max_rad);
    cmd.head_pan_rad = std::clamp(cmd.head_pan_rad, head.pan_min_rad, head.pan_max_rad);
  }
  return cmd;
}

int SkillContext::ticks_per_step() const {
  return std::max(1, static_cast<int>(std::lround(walk.step_period_s() / kTickS)));
}

}  // namespace legged::robot::skills
