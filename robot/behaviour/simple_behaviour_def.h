// The simple behaviour's parameters (section `simple_behaviour` of a team
// config; simple_behaviour.h): the baseline the seed's roles are measured
// against. Read only by a team whose behaviour.kind is simple.
#pragma once

#include "common/config/config_reader.h"

namespace legged {

struct SimpleBehaviourDef {
  double behind_ball_m = 0.18;          // approach point behind the ball
  double aligned_rad = 0.45;            // ball and target goal this close in bearing: push
  double search_turn_fraction = 0.6;    // of max turn, while looking for the ball
  double ball_memory_s = 1.5;           // keep walking at a ball unseen this long
};

// Reads the keys above of `section` into *def (absent keys keep their
// values); errors are recorded in `section` and returned by its root's
// finish().
void read_config(ConfigMap section, SimpleBehaviourDef* def);

}  // namespace legged
