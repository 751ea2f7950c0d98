// How late a team reacts (section `reaction` of a team config): the brain
// (robot_brain.h) hands each tick's percepts to the world model this many
// ticks after it perceived them; odometry and the game state are never
// delayed. It applies to every behaviour.
#pragma once

#include "common/config/config_reader.h"

namespace legged {

struct ReactionDef {
  int delay_ticks = 0;  // ticks of 40 ms; 0: percepts are used the tick they are made
};

// Reads the key delay_ticks of `section` into *def (absent keeps its
// value); errors are recorded in `section` and returned by its root's
// finish().
void read_config(ConfigMap section, ReactionDef* def);

}  // namespace legged
