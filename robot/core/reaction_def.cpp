#include "robot/core/reaction_def.h"

namespace legged {

void read_config(ConfigMap section, ReactionDef* def) {
  section.optional("delay_ticks", &def->delay_ticks, Range{0, 250});
}

}  // namespace legged
