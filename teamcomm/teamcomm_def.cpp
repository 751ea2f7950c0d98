#include "teamcomm/teamcomm_def.h"

namespace legged {

void read_config(ConfigMap section, TeamcommDef* def) {
  section.optional("send_every_ticks", &def->send_every_ticks, Range{1, 250})
      .optional("stale_after_ticks", &def->stale_after_ticks, Range{1, 2500});
}

}  // namespace legged
