// The draw (seed chapter 10): twelve teams into four pools of three, with
// every "separate" group (the top teams of the previous year; the new
// teams) spread over different pools.
//
// Contract:
//   draw_pools(teams, separate, seed) -> kPoolCount pools, or an error when
//                                        the groups cannot all be kept apart
// Deterministic: the same inputs give the same pools, on every platform
// (RngStream, RngEntity::kTournament). Every constraint-satisfying draw is
// reachable. The draw also fixes each pool's lots: the order the last
// tie-break uses (drawn here, before any match, so it cannot depend on
// results or on the order they are recorded in).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "referee/tournament/tournament_def.h"

namespace legged::referee::tournament {

struct Pool {
  char letter = 'A';
  // Draw order: the most constrained team (top seed) first. Fixes the
  // fixtures: 1: teams[0] v teams[1], 2: teams[2] v teams[0], 3: teams[1] v teams[2].
  std::vector<std::string> teams;
  // The pool's teams in lots order: earlier wins a tie no other step breaks.
  std::vector<std::string> lots;
};

Expected<std::vector<Pool>> draw_pools(const std::vector<std::string>& teams,
                                       const std::vector<std::vector<std::string>>& separate, uint64_t seed);

inline Expected<std::vector<Pool>> draw_pools(const TournamentDef& def) {
  return draw_pools(def.teams, def.separate, def.seed);
}

}  // namespace legged::referee::tournament
