// Match results and pool standings.
//
// Contract:
//   pool_standings(pool, matches, points) -> the pool's teams best first,
//       each row saying which tie-break step put it above the next row
// Tie-breaks, in order (seed chapter 10 gives 3/1/0 points; the later steps
// are this project's choice, the usual football ones):
//   1. points  2. goal difference  3. goals for
//   4. head-to-head: points from the matches among the teams still tied
//   5. lots: the order drawn with the pool (Pool::lots), so a tie that no
//      result breaks is still decided the same way for the same seed.
// In a pool of three, step 4 separates two teams only: three teams level
// on steps 1-3 are level in the matches among themselves too.
// Matches not yet played count for nothing; a partial table is valid.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "referee/tournament/draw.h"
#include "referee/tournament/shootout.h"
#include "referee/tournament/tournament_def.h"

namespace legged::referee::tournament {

enum class ForfeitBy { kNone, kHome, kAway, kBoth };

struct MatchResult {
  int home_goals = 0;
  int away_goals = 0;
  // Only for a drawn knockout match, and then required.
  std::optional<Shootout> shootout;
  // Set by the tournament for the config's forfeits; record() refuses it.
  ForfeitBy forfeit = ForfeitBy::kNone;

  bool operator==(const MatchResult& o) const {
    return home_goals == o.home_goals && away_goals == o.away_goals && shootout == o.shootout && forfeit == o.forfeit;
  }
};

struct PlayedMatch {
  std::string home;
  std::string away;
  MatchResult result;
};

// Points each side earns (a forfeiting side earns `loss` whatever the score).
int home_points(const MatchResult& r, const PointsDef& points);
int away_points(const MatchResult& r, const PointsDef& points);

enum class TieBreak { kNone, kPoints, kGoalDifference, kGoalsFor, kHeadToHead, kLots };
const char* tie_break_name(TieBreak t);

struct StandingRow {
  std::string team;
  int played = 0;
  int won = 0;
  int drawn = 0;
  int lost = 0;
  int goals_for = 0;
  int goals_against = 0;
  int points = 0;
  // The step that ranks this row above the next one (kNone on the last row).
  TieBreak above_next_by = TieBreak::kNone;
  int goal_difference() const { return goals_for - goals_against; }
};

std::vector<StandingRow> pool_standings(const Pool& pool, const std::vector<PlayedMatch>& matches,
                                        const PointsDef& points);

}  // namespace legged::referee::tournament
