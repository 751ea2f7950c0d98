// The result of a match as the referee saw it, for the app to write as JSON.
//
// REQUIRES: a RefereeCore, usually finished (a summary of a match still
//           running gives the score so far).
// PROVIDES: MatchSummary: team names (home plays red, away blue), the score,
//           the ticks stepped and the simulated seconds they span, and every
//           event in the order decided.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "referee/rules/referee_core.h"

namespace legged::referee {

struct MatchSummary {
  std::string home;
  std::string away;
  int score_home = 0;
  int score_away = 0;
  int64_t ticks = 0;   // step() calls
  double sim_s = 0.0;  // ticks * kTickS
  std::vector<GameEvent> events;
};

MatchSummary summarize(const RefereeCore& core);

}  // namespace legged::referee
