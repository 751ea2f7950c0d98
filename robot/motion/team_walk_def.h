// How a team walks (section `walk` of a team config; docs/locomotion.md):
// which motion stage runs and the PWalk parameters the behaviour's walk
// requests are limited to. "A step" is one half locus cycle of PG x 8 ms
// (seed appendix). PWalkMotion (pwalk_motion.h) and the skills' walk
// limits (behaviour/skills/skill_context.h) read it.
#pragma once

#include <optional>
#include <string>

#include "common/config/config_reader.h"
#include "common/core/timing.h"
#include "common/core/walk_type.h"
#include "robot/motion/walk_profile.h"

namespace legged {

// Which motion stage turns the behaviour's walk into joint frames
// (robot/core/robot_brain.h): PWalk (pwalk_motion.h, the default, for
// worlds that move bodies by their legs) or the thin stage (standing legs,
// for `worldsim --legs off`).
enum class WalkMotion { kPWalk, kThin };

// "pwalk", "thin"; parse returns false for anything else.
const char* walk_motion_name(WalkMotion m);
bool parse_walk_motion(const std::string& text, WalkMotion* out);

struct TeamWalkDef {
  WalkMotion motion = WalkMotion::kPWalk;  // key motion
  WalkType walk_type = WalkType::kTrot;    // a gait: key walk_type, 0 fast trot or 1 trot
  int pg = 80;                             // points on the ground per step, a multiple of 5
  double max_forward_m_per_step = 0.09;    // about 850 cm/min at PG 80
  double max_left_m_per_step = 0.04;
  double max_turn_rad_per_step = 0.6981;   // key max_turn_deg_per_step: 40 degrees
  // Key profile: a walk profile's name (configs/walks/<name>.yaml) or a
  // file (a value with '/' or ending .yaml; relative to the team file's
  // directory). Its walk_type and pg replace the keys above, its
  // max_forward_m_per_step (if any) the team's unless the team sets it,
  // and PWalk takes its stance and odometry calibration for that walk
  // type instead of the appendix table's and robot.yaml's.
  std::optional<WalkProfile> profile;
  double step_period_s() const { return pg * kEffectorFrameS; }
};

// Reads the keys above of `section` into *def (absent keys keep their
// values); `team_dir` is the directory of the team file, against which a
// profile is found. Errors (a bad or missing profile, an unknown motion,
// a PG not a multiple of 5) are recorded in `section` and returned by its
// root's finish().
void read_config(ConfigMap section, const std::string& team_dir, TeamWalkDef* def);

}  // namespace legged
