#include "robot/behaviour/simple_behaviour_def.h"

namespace legged {

void read_config(ConfigMap section, SimpleBehaviourDef* def) {
  section.optional("behind_ball_m", &def->behind_ball_m, Range{0.0, 1.0})
      .optional("aligned_rad", &def->aligned_rad, Range{0.0, 3.2})
      .optional("search_turn_fraction", &def->search_turn_fraction, Range{0.0, 1.0})
      .optional("ball_memory_s", &def->ball_memory_s, Range{0.0, 60.0});
}

}  // namespace legged
