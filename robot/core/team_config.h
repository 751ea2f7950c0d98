// A team's configuration (configs/teams/<name>.yaml): teams differ only by
// these files, never by code forks. Each section is the definition of the
// module that reads it, declared beside that module with its defaults and
// its reader; every section is optional.
//
//   section            definition            read by
//   walk               TeamWalkDef           the motion stage, the skills' walk limits
//   simple_behaviour   SimpleBehaviourDef    SimpleBehaviour (behaviour.kind simple only)
//   behaviour          BehaviourDef          make_behaviour, SeedBehaviour
//   localisation       LocalisationDef       make_world_model
//   teamcomm           TeamcommDef           TeamMailbox
//   reaction           ReactionDef           the brain's percept delay
//
// load() refuses, as `<file>:<line>: <section>.<key>: <what>`, a missing
// display_name, a value out of range, an unknown key, and a key that the
// team's behaviour does not read (simple_behaviour with kind seed, seed
// parameters with kind simple).
#pragma once

#include <string>

#include "common/core/status.h"
#include "robot/behaviour/behaviour_def.h"
#include "robot/behaviour/simple_behaviour_def.h"
#include "robot/core/reaction_def.h"
#include "robot/localisation/localisation_def.h"
#include "robot/motion/team_walk_def.h"
#include "teamcomm/teamcomm_def.h"

namespace legged {

struct TeamConfig {
  std::string name;           // file stem, e.g. "unsw"
  std::string display_name;   // e.g. "UNSW United"
  TeamWalkDef walk;
  SimpleBehaviourDef simple;
  BehaviourDef behaviour;
  LocalisationDef localisation;
  TeamcommDef teamcomm;
  ReactionDef reaction;

  static Expected<TeamConfig> load(const std::string& path);
};

}  // namespace legged
