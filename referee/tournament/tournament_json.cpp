#include "referee/tournament/tournament_json.h"

namespace legged::referee::tournament {

using nlohmann::json;

namespace {

const char* forfeit_name(ForfeitBy f) {
  switch (f) {
    case ForfeitBy::kNone:
      return "none";
    case ForfeitBy::kHome:
      return "home";
    case ForfeitBy::kAway:
      return "away";
    case ForfeitBy::kBoth:
      return "both";
  }
  return "none";
}

json kicks_json(const std::vector<bool>& kicks) {
  json a = json::array();
  for (bool k : kicks) a.push_back(k ? 1 : 0);
  return a;
}

std::vector<bool> kicks_from(const json& a) {
  std::vector<bool> kicks;
  for (const auto& k : a) kicks.push_back(k.get<int>() != 0);
  return kicks;
}

}  // namespace

json def_to_json(const TournamentDef& def) {
  json forfeits = json::array();
  for (const auto& f : def.forfeits) forfeits.push_back({{"team", f.team}, {"against", f.against}});
  return {{"name", def.name},
          {"display_name", def.display_name},
          {"seed", def.seed},
          {"half_s", def.half_s},
          {"points", {{"win", def.points.win}, {"draw", def.points.draw}, {"loss", def.points.loss}}},
          {"teams", def.teams},
          {"separate", def.separate},
          {"forfeits", forfeits},
          {"forfeit_goals", def.forfeit_goals},
          {"max_sudden_death_rounds", def.max_sudden_death_rounds}};
}

Expected<TournamentDef> def_from_json(const json& j) {
  try {
    TournamentDef def;
    def.name = j.at("name").get<std::string>();
    def.display_name = j.at("display_name").get<std::string>();
    def.seed = j.at("seed").get<uint64_t>();
    def.half_s = j.at("half_s").get<double>();
    def.points.win = j.at("points").at("win").get<int>();
    def.points.draw = j.at("points").at("draw").get<int>();
    def.points.loss = j.at("points").at("loss").get<int>();
    def.teams = j.at("teams").get<std::vector<std::string>>();
    def.separate = j.at("separate").get<std::vector<std::vector<std::string>>>();
    for (const auto& f : j.at("forfeits")) {
      def.forfeits.push_back({f.at("team").get<std::string>(), f.at("against").get<std::vector<std::string>>()});
    }
    def.forfeit_goals = j.at("forfeit_goals").get<int>();
    def.max_sudden_death_rounds = j.at("max_sudden_death_rounds").get<int>();
    Status s = validate_tournament(def);
    if (!s.ok()) return Status::Error("resume: " + s.message());
    return def;
  } catch (const json::exception& e) {
    return Status::Error(std::string("resume: def: ") + e.what());
  }
}

json result_to_json(const MatchResult& r) {
  json j = {{"home_goals", r.home_goals}, {"away_goals", r.away_goals}};
  if (r.shootout) {
    j["shootout"] = {{"home", kicks_json(r.shootout->home_kicks)}, {"away", kicks_json(r.shootout->away_kicks)}};
    if (r.shootout->by_lot) j["shootout"]["by_lot"] = *r.shootout->by_lot == Side::kHome ? "home" : "away";
  }
  if (r.forfeit != ForfeitBy::kNone) j["forfeit"] = forfeit_name(r.forfeit);
  return j;
}

Expected<MatchResult> result_from_json(const json& j) {
  try {
    MatchResult r;
    r.home_goals = j.at("home_goals").get<int>();
    r.away_goals = j.at("away_goals").get<int>();
    if (j.contains("shootout")) {
      std::optional<Side> by_lot;
      if (j.at("shootout").contains("by_lot")) {
        const std::string lot = j.at("shootout").at("by_lot").get<std::string>();
        if (lot != "home" && lot != "away")
          return Status::Error("resume: result: shoot-out lot '" + lot + "' is not home or away");
        by_lot = lot == "home" ? Side::kHome : Side::kAway;
      }
      r.shootout.emplace(kicks_from(j.at("shootout").at("home")), kicks_from(j.at("shootout").at("away")), by_lot);
    }
    if (j.contains("forfeit")) {
      const std::string f = j.at("forfeit").get<std::string>();
      r.forfeit = f == "home"   ? ForfeitBy::kHome
                  : f == "away" ? ForfeitBy::kAway
                  : f == "both" ? ForfeitBy::kBoth
                                : ForfeitBy::kNone;
      if (r.forfeit == ForfeitBy::kNone)
        return Status::Error("resume: result: forfeit '" + f + "' is not home, away or both");
    }
    return r;
  } catch (const json::exception& e) {
    return Status::Error(std::string("resume: result: ") + e.what());
  }
}

json to_json(const Tournament& t) {
  json pools = json::array();
  for (const auto& p : t.pools()) {
    pools.push_back({{"pool", std::string(1, p.letter)}, {"teams", p.teams}, {"lots", p.lots}});
  }
  json results = json::array();
  for (const auto& f : t.fixtures()) {
    const MatchResult* r = t.result(f.id);
    if (!r) continue;
    json j = result_to_json(*r);
    j["id"] = f.id;
    j["home"] = f.home;
    j["away"] = f.away;
    results.push_back(j);
  }
  return {{"format", kStateFormat}, {"def", def_to_json(t.def())}, {"pools", pools}, {"results", results}};
}

Expected<Tournament> tournament_from_json(const json& j) {
  try {
    if (!j.is_object() || j.value("format", "") != kStateFormat) {
      return Status::Error(std::string("resume: not a tournament state (expected \"format\": \"") + kStateFormat +
                           "\")");
    }
    auto def = def_from_json(j.at("def"));
    if (!def) return def.status();
    std::vector<Pool> pools;
    for (const auto& p : j.at("pools")) {
      Pool pool;
      pool.teams = p.at("teams").get<std::vector<std::string>>();
      pool.lots = p.at("lots").get<std::vector<std::string>>();
      pools.push_back(pool);
    }
    auto t = Tournament::create(*def);
    if (!t) return Status::Error("resume: " + t.status().message());
    bool same_draw = pools.size() == t->pools().size();
    for (size_t p = 0; same_draw && p < pools.size(); ++p) {
      same_draw = pools[p].teams == t->pools()[p].teams && pools[p].lots == t->pools()[p].lots;
    }
    if (!same_draw) {
      return Status::Error("resume: the stored pools are not the draw of seed " + std::to_string(def->seed));
    }
    // Replay in schedule order: a result can only follow the ones it depends on.
    std::map<std::string, json> stored;
    for (const auto& r : j.at("results")) {
      const std::string id = r.at("id").get<std::string>();
      if (!stored.emplace(id, r).second) return Status::Error("resume: " + id + ": stored twice");
    }
    for (const auto& f : t->fixtures()) {
      auto it = stored.find(f.id);
      if (it == stored.end()) continue;
      auto r = result_from_json(it->second);
      if (!r) return Status::Error(r.status().message() + " (" + f.id + ")");
      const Fixture now = *t->fixture(f.id);
      if (it->second.at("home").get<std::string>() != now.home ||
          it->second.at("away").get<std::string>() != now.away) {
        return Status::Error("resume: " + f.id + ": stored teams " + it->second.at("home").get<std::string>() + " v " +
                             it->second.at("away").get<std::string>() + " differ from the bracket's " + now.home +
                             " v " + now.away);
      }
      if (r->forfeit != ForfeitBy::kNone) {
        const MatchResult* made = t->result(f.id);
        if (!made || !(*made == *r)) return Status::Error("resume: " + f.id + ": a forfeit the def does not give");
      } else {
        Status s = t->record(f.id, *r);
        if (!s.ok()) return Status::Error("resume: " + s.message());
      }
      stored.erase(it);
    }
    if (!stored.empty()) return Status::Error("resume: unknown match '" + stored.begin()->first + "'");
    for (const auto& f : t->fixtures()) {
      const MatchResult* r = t->result(f.id);
      if (r && r->forfeit != ForfeitBy::kNone) {
        // Every forfeit the def gives must have been in the file too.
        bool found = false;
        for (const auto& s : j.at("results")) found = found || s.at("id").get<std::string>() == f.id;
        if (!found) return Status::Error("resume: " + f.id + ": the def's forfeit is missing from the state");
      }
    }
    return t;
  } catch (const json::exception& e) {
    return Status::Error(std::string("resume: ") + e.what());
  }
}

}  // namespace legged::referee::tournament
