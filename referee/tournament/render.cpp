#include "referee/tournament/render.h"

#include <sstream>

#include "referee/tournament/tournament_json.h"

namespace legged::referee::tournament {

using nlohmann::json;

namespace {

// Where a knockout side comes from, for a match whose teams are not known.
std::string source_text(const Fixture& f, bool home) {
  static const char* kQf[4][2] = {{"A1", "B2"}, {"B1", "A2"}, {"C1", "D2"}, {"D1", "C2"}};
  if (f.stage == Stage::kQuarterFinal) return std::string("pool ") + kQf[f.id[3] - '1'][home ? 0 : 1];
  if (f.id == "sf-1") return home ? "winner qf-1" : "winner qf-3";
  if (f.id == "sf-2") return home ? "winner qf-2" : "winner qf-4";
  if (f.id == "third") return home ? "loser sf-1" : "loser sf-2";
  return home ? "winner sf-1" : "winner sf-2";
}

std::string side(const Fixture& f, bool home) {
  const std::string& team = home ? f.home : f.away;
  return team.empty() ? "(" + source_text(f, home) + ")" : team;
}

}  // namespace

std::string score_text(const MatchResult& r) {
  std::string s = std::to_string(r.home_goals) + "-" + std::to_string(r.away_goals);
  if (r.shootout) {
    s += " (" + std::to_string(r.shootout->home_goals()) + "-" + std::to_string(r.shootout->away_goals()) + " pens" +
         (r.shootout->by_lot ? std::string(*r.shootout->by_lot == Side::kHome ? ", home" : ", away") + " by lot" : "") +
         ")";
  }
  if (r.forfeit != ForfeitBy::kNone) s += " (forfeit)";
  return s;
}

std::string pool_tables_markdown(const Tournament& t) {
  std::ostringstream os;
  for (int p = 0; p < kPoolCount; ++p) {
    const bool complete = t.pool_complete(p);
    os << "### Pool " << t.pools()[p].letter << (complete ? "" : " (in progress)") << "\n\n";
    os << "| # | Team | P | W | D | L | GF | GA | GD | Pts | |\n";
    os << "|---|------|---|---|---|---|----|----|----|-----|---|\n";
    const auto rows = t.standings(p);
    for (size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      std::string note;
      if (complete) note = i + 1 < rows.size() ? "qualified" : "out";
      if (complete && r.above_next_by != TieBreak::kNone && r.above_next_by != TieBreak::kPoints) {
        note += std::string(" (above next on ") + tie_break_name(r.above_next_by) + ")";
      }
      os << "| " << i + 1 << " | " << r.team << " | " << r.played << " | " << r.won << " | " << r.drawn << " | "
         << r.lost << " | " << r.goals_for << " | " << r.goals_against << " | " << r.goal_difference() << " | "
         << r.points << " | " << note << " |\n";
    }
    os << "\n";
    for (const auto& f : t.fixtures()) {
      if (f.pool != p) continue;
      const MatchResult* r = t.result(f.id);
      os << "- " << f.id << ": " << f.home << " v " << f.away << (r ? " " + score_text(*r) : "") << "\n";
    }
    os << "\n";
  }
  return os.str();
}

std::string bracket_markdown(const Tournament& t) {
  std::ostringstream os;
  os << "| Match | Stage | Home | Away | Score | Winner |\n";
  os << "|-------|-------|------|------|-------|--------|\n";
  for (const auto& f : t.fixtures()) {
    if (!f.knockout()) continue;
    const MatchResult* r = t.result(f.id);
    os << "| " << f.id << " | " << stage_name(f.stage) << " | " << side(f, true) << " | " << side(f, false) << " | "
       << (r ? score_text(*r) : "") << " | " << t.winner(f.id).value_or("") << " |\n";
  }
  return os.str();
}

std::string report_markdown(const Tournament& t) {
  std::ostringstream os;
  os << "# " << (t.def().display_name.empty() ? t.def().name : t.def().display_name) << "\n\n";
  os << "Seed " << t.def().seed << ", points " << t.def().points.win << "/" << t.def().points.draw << "/"
     << t.def().points.loss << ".\n\n## Pools\n\n"
     << pool_tables_markdown(t) << "## Knockout\n\n"
     << bracket_markdown(t) << "\n";
  if (auto p = t.placings()) {
    os << "## Placings\n\n1. " << p->champion << "\n2. " << p->runner_up << "\n3. " << p->third << "\n4. " << p->fourth
       << "\n";
  }
  return os.str();
}

json pool_tables_json(const Tournament& t) {
  json pools = json::array();
  for (int p = 0; p < kPoolCount; ++p) {
    const bool complete = t.pool_complete(p);
    json rows = json::array();
    const auto table = t.standings(p);
    for (size_t i = 0; i < table.size(); ++i) {
      const auto& r = table[i];
      rows.push_back({{"team", r.team},
                      {"played", r.played},
                      {"won", r.won},
                      {"drawn", r.drawn},
                      {"lost", r.lost},
                      {"goals_for", r.goals_for},
                      {"goals_against", r.goals_against},
                      {"goal_difference", r.goal_difference()},
                      {"points", r.points},
                      {"qualified", complete && i + 1 < table.size()},
                      {"above_next_by", tie_break_name(r.above_next_by)}});
    }
    pools.push_back({{"pool", std::string(1, t.pools()[p].letter)}, {"complete", complete}, {"rows", rows}});
  }
  return pools;
}

json bracket_json(const Tournament& t) {
  json matches = json::array();
  for (const auto& f : t.fixtures()) {
    if (!f.knockout()) continue;
    json m = {{"id", f.id},
              {"stage", stage_name(f.stage)},
              {"home", side(f, true)},
              {"away", side(f, false)},
              {"match_seed", f.match_seed}};
    if (const MatchResult* r = t.result(f.id)) m["result"] = result_to_json(*r);
    if (auto w = t.winner(f.id)) m["winner"] = *w;
    matches.push_back(m);
  }
  json out = {{"matches", matches}};
  if (auto p = t.placings()) {
    out["placings"] = {
        {"champion", p->champion}, {"runner_up", p->runner_up}, {"third", p->third}, {"fourth", p->fourth}};
  }
  return out;
}

}  // namespace legged::referee::tournament
