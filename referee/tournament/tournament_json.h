// The tournament's state as JSON, for `legged tournament --resume`.
//
// Contract:
//   to_json(t)              -> {"format", "def", "pools", "results"}
//   tournament_from_json(j) -> the same state, or "resume: what" when the
//       JSON is malformed, its draw is not the draw of its seed, or a stored
//       result would be refused by record()
// The state is the definition, the draw and the results; everything else
// (standings, bracket, next matches) is recomputed, so
// to_json(*tournament_from_json(to_json(t))) == to_json(t). Results are
// replayed through record() in schedule order, so a hand-edited file cannot
// smuggle in an invalid result. Forfeit results are recreated from the def.
#pragma once

#include <nlohmann/json.hpp>

#include "common/core/status.h"
#include "referee/tournament/tournament.h"

namespace legged::referee::tournament {

inline constexpr const char* kStateFormat = "legged-tournament/1";

nlohmann::json def_to_json(const TournamentDef& def);
Expected<TournamentDef> def_from_json(const nlohmann::json& j);

nlohmann::json result_to_json(const MatchResult& r);
Expected<MatchResult> result_from_json(const nlohmann::json& j);

nlohmann::json to_json(const Tournament& t);
Expected<Tournament> tournament_from_json(const nlohmann::json& j);

}  // namespace legged::referee::tournament
