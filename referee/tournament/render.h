// Reports of a tournament's state: pool tables and the knockout bracket, as
// Markdown (for people) and JSON (for tools and the --json line).
//
// Contract: pure functions of the state; teams are shown by their
// team-config names. A match not yet known shows where its teams come
// from ("winner qf-1"), a match not yet played shows no score.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "referee/tournament/tournament.h"

namespace legged::referee::tournament {

std::string pool_tables_markdown(const Tournament& t);
std::string bracket_markdown(const Tournament& t);
// Heading, pool tables, bracket and (once known) the placings.
std::string report_markdown(const Tournament& t);

// [{"pool": "A", "complete": bool, "rows": [{"team", "played", ..., "points",
//   "qualified": bool, "above_next_by": "goal difference"}]}]
nlohmann::json pool_tables_json(const Tournament& t);
// [{"id", "stage", "home", "away", "result"?: {...}, "winner"?}] for the
// knockout matches, plus "placings" when known.
nlohmann::json bracket_json(const Tournament& t);

// "2-1", "1-1 (4-3 pens)", "3-0 (forfeit)"
std::string score_text(const MatchResult& r);

}  // namespace legged::referee::tournament
