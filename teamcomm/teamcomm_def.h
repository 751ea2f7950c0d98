// A team's team-message timing (section `teamcomm` of a team config,
// docs/teamcomm.md): how often a robot tells its teammates, and how old a
// teammate's report may be and still be delivered. Durations in ticks of
// 40 ms. TeamMailbox (team_mailbox.h) applies it.
#pragma once

#include "common/config/config_reader.h"

namespace legged {

struct TeamcommDef {
  int send_every_ticks = 5;    // a report every 5 ticks = 5 Hz at 25 Hz
  int stale_after_ticks = 25;  // reports older than 1 s are not delivered
};

// Reads the keys send_every_ticks and stale_after_ticks of `section` into
// *def (absent keys keep their values); errors are recorded in `section`
// and returned by its root's finish().
void read_config(ConfigMap section, TeamcommDef* def);

}  // namespace legged
