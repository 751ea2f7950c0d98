#include "referee/tournament/tournament_def.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "common/config/config_reader.h"

namespace legged::referee::tournament {

namespace {

bool plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The checks shared by the loader and validate_tournament(); `fail(key, what,
// index)` reports the first problem at the key it concerns (index: which
// separate group, else 0).
template <typename Fail>
void check_def(const TournamentDef& def, Fail&& fail) {
  if (static_cast<int>(def.teams.size()) != kTeamCount) {
    fail("teams",
         "expected " + std::to_string(kTeamCount) + " teams (" + std::to_string(kPoolCount) + " pools of " +
             std::to_string(kPoolSize) + "), got " + std::to_string(def.teams.size()),
         0);
    return;
  }
  std::set<std::string> seen;
  for (const auto& t : def.teams) {
    if (!plain_name(t)) return fail("teams", "'" + t + "' is not a team-config name ([a-z0-9_-]+)", 0);
    if (!seen.insert(t).second) return fail("teams", "'" + t + "' is listed twice", 0);
  }
  if (def.points.win <= def.points.draw || def.points.draw < def.points.loss) {
    return fail("points", "need win > draw >= loss", 0);
  }
  for (size_t g = 0; g < def.separate.size(); ++g) {
    const auto& group = def.separate[g];
    std::set<std::string> members;
    for (const auto& t : group) {
      if (!contains(def.teams, t)) return fail("separate", "'" + t + "' is not one of the teams", g);
      if (!members.insert(t).second) return fail("separate", "'" + t + "' is listed twice", g);
    }
    if (static_cast<int>(group.size()) > kPoolCount) {
      return fail("separate",
                  "a group of " + std::to_string(group.size()) + " teams cannot go to " + std::to_string(kPoolCount) +
                      " different pools",
                  g);
    }
  }
  for (const auto& f : def.forfeits) {
    if (!contains(def.teams, f.team)) return fail("forfeits", "'" + f.team + "' is not one of the teams", 0);
    for (const auto& o : f.against) {
      if (!contains(def.teams, o) || o == f.team) {
        return fail("forfeits", "'" + o + "' is not an opponent of '" + f.team + "'", 0);
      }
    }
  }
}

}  // namespace

bool TournamentDef::forfeits_against(const std::string& team, const std::string& opponent) const {
  for (const auto& f : forfeits) {
    if (f.team == team && (f.against.empty() || contains(f.against, opponent))) return true;
  }
  return false;
}

Status validate_tournament(const TournamentDef& def) {
  std::string error;
  check_def(def, [&](const std::string& key, const std::string& what, int group) {
    if (!error.empty()) return;
    error = "tournament: " + key;
    if (key == "separate") error += "[" + std::to_string(group) + "]";
    error += ": " + what;
  });
  return error.empty() ? Status::Ok() : Status::Error(error);
}

Expected<TournamentDef> load_tournament(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  TournamentDef def;
  def.name = std::filesystem::path(path).stem().string();
  ConfigMap root = file->root();

  int seed = static_cast<int>(def.seed);
  root.optional("display_name", &def.display_name)
      .optional("seed", &seed, Range{0, 2147483647})
      .optional("half_s", &def.half_s, Range{1.0, 3600.0})
      .optional("teams", &def.teams)
      .optional("forfeit_goals", &def.forfeit_goals, Range{0, 100})
      .optional("max_sudden_death_rounds", &def.max_sudden_death_rounds, Range{1, 10000});
  def.seed = static_cast<uint64_t>(seed);
  std::vector<std::string> separate_keys;  // the key each def.separate group came from
  if (!root.has("teams")) root.fail("teams", "missing required key");

  ConfigMap points = root.child("points");
  points.optional("win", &def.points.win, Range{0, 100})
      .optional("draw", &def.points.draw, Range{0, 100})
      .optional("loss", &def.points.loss, Range{0, 100});

  // The seed's two draw constraints (chapter 10): the top teams of the last
  // tournament in different pools, and the new teams in different pools.
  for (const char* group : {"top_seeds", "new_teams"}) {
    if (!root.has(group)) continue;
    std::vector<std::string> members;
    root.optional(group, &members);
    def.separate.push_back(members);
    separate_keys.push_back(group);
  }

  // forfeits: {<team>: {against: [opponents] | [all]}}: keys other than
  // the tournament's teams are left unread, so finish() reports them.
  ConfigMap forfeits = root.child("forfeits");
  for (const auto& team : def.teams) {
    if (!forfeits.has(team)) continue;
    ConfigMap f = forfeits.child(team);
    ForfeitDef fd{team, {}};
    if (!f.has("against")) f.fail("against", "missing required key (a list of opponents, or [all])");
    f.optional("against", &fd.against);
    if (fd.against == std::vector<std::string>{"all"})
      fd.against.clear();
    else if (fd.against.empty() && f.has("against"))
      f.fail("against", "empty list (write [all])");
    def.forfeits.push_back(std::move(fd));
  }

  Status s = root.finish();
  if (!s.ok()) return s;
  // Cross-key checks, reported at the key they concern.
  std::string error;
  check_def(def, [&](const std::string& key, const std::string& what, int group) {
    if (!error.empty()) return;
    if (key == "points")
      error = points.where("win") + ": " + what;
    else if (key == "separate")
      error = root.where(separate_keys[group]) + ": " + what;
    else
      error = root.where(key) + ": " + what;
  });
  if (!error.empty()) return Status::Error(error);
  return def;
}

}  // namespace legged::referee::tournament
