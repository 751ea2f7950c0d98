#include "referee/rules/result_summary.h"

namespace legged::referee {

MatchSummary summarize(const RefereeCore& core) {
  const GameState& s = core.state();
  MatchSummary m;
  m.home = s.teams[0].name;
  m.away = s.teams[1].name;
  m.score_home = s.teams[0].score;
  m.score_away = s.teams[1].score;
  m.ticks = core.ticks_stepped();
  m.sim_s = static_cast<double>(m.ticks) * kTickS;
  m.events = core.events();
  return m;
}

}  // namespace legged::referee
