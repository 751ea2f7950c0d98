#include "referee/tournament/standings.h"

#include <algorithm>
#include <map>

namespace legged::referee::tournament {

namespace {

int points_for(int goals, int against, bool forfeited, bool other_forfeited, const PointsDef& p) {
  if (forfeited) return p.loss;
  if (other_forfeited) return p.win;
  return goals > against ? p.win : goals == against ? p.draw : p.loss;
}

bool home_forfeited(const MatchResult& r) { return r.forfeit == ForfeitBy::kHome || r.forfeit == ForfeitBy::kBoth; }
bool away_forfeited(const MatchResult& r) { return r.forfeit == ForfeitBy::kAway || r.forfeit == ForfeitBy::kBoth; }

bool in_pool(const Pool& pool, const std::string& team) {
  return std::find(pool.teams.begin(), pool.teams.end(), team) != pool.teams.end();
}

}  // namespace

int home_points(const MatchResult& r, const PointsDef& p) {
  return points_for(r.home_goals, r.away_goals, home_forfeited(r), away_forfeited(r), p);
}
int away_points(const MatchResult& r, const PointsDef& p) {
  return points_for(r.away_goals, r.home_goals, away_forfeited(r), home_forfeited(r), p);
}

const char* tie_break_name(TieBreak t) {
  switch (t) {
    case TieBreak::kNone:
      return "none";
    case TieBreak::kPoints:
      return "points";
    case TieBreak::kGoalDifference:
      return "goal difference";
    case TieBreak::kGoalsFor:
      return "goals for";
    case TieBreak::kHeadToHead:
      return "head-to-head";
    case TieBreak::kLots:
      return "lots";
  }
  return "none";
}

std::vector<StandingRow> pool_standings(const Pool& pool, const std::vector<PlayedMatch>& matches,
                                        const PointsDef& points) {
  std::map<std::string, StandingRow> rows;
  for (const auto& t : pool.teams) rows[t].team = t;
  for (const auto& m : matches) {
    if (!in_pool(pool, m.home) || !in_pool(pool, m.away)) continue;
    const MatchResult& r = m.result;
    StandingRow& h = rows[m.home];
    StandingRow& a = rows[m.away];
    const int hp = home_points(r, points);
    const int ap = away_points(r, points);
    h.played++, a.played++;
    h.goals_for += r.home_goals, h.goals_against += r.away_goals;
    a.goals_for += r.away_goals, a.goals_against += r.home_goals;
    h.points += hp, a.points += ap;
    // A forfeit is a loss for the side that forfeited, whatever the score.
    const int outcome = home_forfeited(r) || away_forfeited(r)
                            ? (away_forfeited(r) - home_forfeited(r))
                            : (r.home_goals > r.away_goals) - (r.home_goals < r.away_goals);
    const bool both_lost = r.forfeit == ForfeitBy::kBoth;
    (both_lost ? h.lost : outcome > 0 ? h.won : outcome == 0 ? h.drawn : h.lost)++;
    (both_lost ? a.lost : outcome < 0 ? a.won : outcome == 0 ? a.drawn : a.lost)++;
  }

  // Head-to-head points of `team` against the teams of `group`.
  auto h2h = [&](const std::string& team, const std::vector<std::string>& group) {
    int total = 0;
    auto member = [&](const std::string& t) { return std::find(group.begin(), group.end(), t) != group.end(); };
    for (const auto& m : matches) {
      if (m.home == team && member(m.away)) total += home_points(m.result, points);
      if (m.away == team && member(m.home)) total += away_points(m.result, points);
    }
    return total;
  };
  auto lots_rank = [&](const std::string& team) {
    return std::find(pool.lots.begin(), pool.lots.end(), team) - pool.lots.begin();
  };
  auto key = [&](const StandingRow& r) { return std::make_tuple(r.points, r.goal_difference(), r.goals_for); };

  std::vector<StandingRow> table;
  for (const auto& t : pool.teams) table.push_back(rows[t]);
  std::sort(table.begin(), table.end(), [&](const auto& a, const auto& b) { return key(a) > key(b); });
  // Each run of teams level on steps 1-3 is ordered by steps 4 and 5.
  std::vector<std::vector<std::string>> tied_with(table.size());
  for (size_t begin = 0; begin < table.size();) {
    size_t end = begin + 1;
    while (end < table.size() && key(table[end]) == key(table[begin])) ++end;
    std::vector<std::string> group;
    for (size_t i = begin; i < end; ++i) group.push_back(table[i].team);
    std::sort(table.begin() + begin, table.begin() + end, [&](const auto& a, const auto& b) {
      const int ha = h2h(a.team, group);
      const int hb = h2h(b.team, group);
      if (ha != hb) return ha > hb;
      return lots_rank(a.team) < lots_rank(b.team);
    });
    for (size_t i = begin; i < end; ++i) tied_with[i] = group;
    begin = end;
  }
  for (size_t i = 0; i + 1 < table.size(); ++i) {
    const StandingRow& a = table[i];
    const StandingRow& b = table[i + 1];
    if (a.points != b.points)
      table[i].above_next_by = TieBreak::kPoints;
    else if (a.goal_difference() != b.goal_difference())
      table[i].above_next_by = TieBreak::kGoalDifference;
    else if (a.goals_for != b.goals_for)
      table[i].above_next_by = TieBreak::kGoalsFor;
    else if (h2h(a.team, tied_with[i]) != h2h(b.team, tied_with[i]))
      table[i].above_next_by = TieBreak::kHeadToHead;
    else
      table[i].above_next_by = TieBreak::kLots;
  }
  return table;
}

}  // namespace legged::referee::tournament
