#include "referee/tournament/tournament.h"

#include <algorithm>
#include <set>

#include "common/core/rng.h"

namespace legged::referee::tournament {

namespace {

constexpr uint64_t kMatchSeedStream = 100;  // + match index, within kTournament
constexpr int kMaxGoals = 999;

struct Source {
  enum Kind { kPoolTeam, kPoolPlace, kWinner, kLoser } kind;
  int a;  // pool, or match index
  int b;  // team index in the pool, or place (0-based)
};

struct Slot {
  std::string id;
  Stage stage;
  int pool;
  Source home;
  Source away;
};

const std::vector<Slot>& schedule() {
  static const std::vector<Slot> slots = [] {
    std::vector<Slot> s;
    const int pairs[3][2] = {{0, 1}, {2, 0}, {1, 2}};
    for (int p = 0; p < kPoolCount; ++p) {
      for (int k = 0; k < 3; ++k) {
        s.push_back({std::string("pool-") + static_cast<char>('A' + p) + "-" + std::to_string(k + 1),
                     Stage::kPool,
                     p,
                     {Source::kPoolTeam, p, pairs[k][0]},
                     {Source::kPoolTeam, p, pairs[k][1]}});
      }
    }
    const int qf[4][2] = {{0, 1}, {1, 0}, {2, 3}, {3, 2}};  // first of pool [0] v second of pool [1]
    for (int q = 0; q < 4; ++q) {
      s.push_back({"qf-" + std::to_string(q + 1),
                   Stage::kQuarterFinal,
                   -1,
                   {Source::kPoolPlace, qf[q][0], 0},
                   {Source::kPoolPlace, qf[q][1], 1}});
    }
    const int qf0 = kPoolCount * 3;
    s.push_back({"sf-1", Stage::kSemiFinal, -1, {Source::kWinner, qf0, 0}, {Source::kWinner, qf0 + 2, 0}});
    s.push_back({"sf-2", Stage::kSemiFinal, -1, {Source::kWinner, qf0 + 1, 0}, {Source::kWinner, qf0 + 3, 0}});
    const int sf0 = qf0 + 4;
    s.push_back({"third", Stage::kThirdPlace, -1, {Source::kLoser, sf0, 0}, {Source::kLoser, sf0 + 1, 0}});
    s.push_back({"final", Stage::kFinal, -1, {Source::kWinner, sf0, 0}, {Source::kWinner, sf0 + 1, 0}});
    return s;
  }();
  return slots;
}

std::string all_ids() {
  std::string ids;
  for (const auto& s : schedule()) ids += (ids.empty() ? "" : ", ") + s.id;
  return ids;
}

std::string score(const MatchResult& r) {
  std::string s = std::to_string(r.home_goals) + "-" + std::to_string(r.away_goals);
  if (r.shootout) {
    s += " (" + std::to_string(r.shootout->home_goals()) + "-" + std::to_string(r.shootout->away_goals()) +
         " on penalties" +
         (r.shootout->by_lot ? std::string(*r.shootout->by_lot == Side::kHome ? ", home" : ", away") + " by lot" : "") +
         ")";
  }
  if (r.forfeit != ForfeitBy::kNone) s += " (forfeit)";
  return s;
}

}  // namespace

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::kPool:
      return "pool";
    case Stage::kQuarterFinal:
      return "quarter-final";
    case Stage::kSemiFinal:
      return "semi-final";
    case Stage::kThirdPlace:
      return "third-place play-off";
    case Stage::kFinal:
      return "final";
  }
  return "pool";
}

uint64_t match_seed(uint64_t tournament_seed, int index) {
  return RngStream(tournament_seed, RngEntity::kTournament, kMatchSeedStream + index).next_u64();
}

Expected<Tournament> Tournament::create(const TournamentDef& def) {
  Status s = validate_tournament(def);
  if (!s.ok()) return s;
  auto pools = draw_pools(def);
  if (!pools) return pools.status();
  return create_with_pools(def, std::move(*pools));
}

Expected<Tournament> Tournament::create_with_pools(const TournamentDef& def, std::vector<Pool> pools) {
  Status s = validate_tournament(def);
  if (!s.ok()) return s;
  if (static_cast<int>(pools.size()) != kPoolCount) {
    return Status::Error("tournament: need " + std::to_string(kPoolCount) + " pools, got " +
                         std::to_string(pools.size()));
  }
  std::multiset<std::string> drawn;
  for (size_t p = 0; p < pools.size(); ++p) {
    auto teams = pools[p].teams;
    auto lots = pools[p].lots;
    std::sort(teams.begin(), teams.end());
    std::sort(lots.begin(), lots.end());
    if (static_cast<int>(teams.size()) != kPoolSize || teams != lots) {
      return Status::Error(std::string("tournament: pool ") + static_cast<char>('A' + p) + ": need " +
                           std::to_string(kPoolSize) + " teams and lots listing the same teams");
    }
    pools[p].letter = static_cast<char>('A' + p);
    drawn.insert(teams.begin(), teams.end());
  }
  if (drawn != std::multiset<std::string>(def.teams.begin(), def.teams.end())) {
    return Status::Error("tournament: the pools do not hold exactly the tournament's teams");
  }
  Tournament t;
  t.def_ = def;
  t.pools_ = std::move(pools);
  for (int i = 0; i < kPoolCount * 3; ++i) {
    const Fixture f = t.resolve(i);
    const bool home_out = def.forfeits_against(f.home, f.away);
    const bool away_out = def.forfeits_against(f.away, f.home);
    if (!home_out && !away_out) continue;
    MatchResult r;
    r.forfeit = home_out && away_out ? ForfeitBy::kBoth : home_out ? ForfeitBy::kHome : ForfeitBy::kAway;
    if (r.forfeit == ForfeitBy::kHome) r.away_goals = def.forfeit_goals;
    if (r.forfeit == ForfeitBy::kAway) r.home_goals = def.forfeit_goals;
    t.results_[f.id] = r;
  }
  return t;
}

int Tournament::index_of(const std::string& id) const {
  const auto& s = schedule();
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::optional<std::string> Tournament::source_team(int index, bool home) const {
  const Source& src = home ? schedule()[index].home : schedule()[index].away;
  switch (src.kind) {
    case Source::kPoolTeam:
      return pools_[src.a].teams[src.b];
    case Source::kPoolPlace:
      if (!pool_complete(src.a)) return std::nullopt;
      return standings(src.a)[src.b].team;
    case Source::kWinner:
      return winner(schedule()[src.a].id);
    case Source::kLoser:
      return loser(schedule()[src.a].id);
  }
  return std::nullopt;
}

Fixture Tournament::resolve(int index) const {
  const Slot& slot = schedule()[index];
  Fixture f;
  f.id = slot.id;
  f.stage = slot.stage;
  f.index = index;
  f.pool = slot.pool;
  f.home = source_team(index, true).value_or("");
  f.away = source_team(index, false).value_or("");
  f.match_seed = match_seed(def_.seed, index);
  return f;
}

std::vector<std::string> Tournament::waiting_for(int index) const {
  std::vector<std::string> waits;
  for (const Source* src : {&schedule()[index].home, &schedule()[index].away}) {
    if (src->kind == Source::kPoolPlace && !pool_complete(src->a)) {
      waits.push_back(std::string("pool ") + static_cast<char>('A' + src->a));
    } else if ((src->kind == Source::kWinner || src->kind == Source::kLoser) &&
               !results_.count(schedule()[src->a].id)) {
      waits.push_back(schedule()[src->a].id);
    }
  }
  return waits;
}

std::vector<Fixture> Tournament::fixtures() const {
  std::vector<Fixture> all;
  for (int i = 0; i < kMatchCount; ++i) all.push_back(resolve(i));
  return all;
}

Expected<Fixture> Tournament::fixture(const std::string& id) const {
  const int i = index_of(id);
  if (i < 0) return Status::Error("tournament: unknown match '" + id + "' (matches: " + all_ids() + ")");
  return resolve(i);
}

std::vector<Fixture> Tournament::next_matches() const {
  std::vector<Fixture> next;
  for (int i = 0; i < kMatchCount; ++i) {
    if (results_.count(schedule()[i].id)) continue;
    Fixture f = resolve(i);
    if (f.teams_known()) next.push_back(std::move(f));
  }
  return next;
}

Status Tournament::record(const std::string& id, const MatchResult& r) {
  const int i = index_of(id);
  if (i < 0) return Status::Error("record: unknown match '" + id + "' (matches: " + all_ids() + ")");
  const Fixture f = resolve(i);
  const std::string what =
      "record: " + id + " (" + (f.teams_known() ? f.home + " v " + f.away : "teams not known") + ")";
  if (auto it = results_.find(id); it != results_.end()) {
    return Status::Error(what + ": already has a result, " + score(it->second));
  }
  if (!f.teams_known()) {
    std::string waits;
    for (const auto& w : waiting_for(i)) waits += (waits.empty() ? "" : ", ") + w;
    return Status::Error(what + ": cannot be played yet, waiting for " + waits);
  }
  if (r.forfeit != ForfeitBy::kNone) {
    return Status::Error(what + ": forfeits come from the tournament config, not from a result");
  }
  if (r.home_goals < 0 || r.away_goals < 0 || r.home_goals > kMaxGoals || r.away_goals > kMaxGoals) {
    return Status::Error(what + ": goals must be in [0, " + std::to_string(kMaxGoals) + "], got " + score(r));
  }
  const bool drawn = r.home_goals == r.away_goals;
  if (!f.knockout() && r.shootout) return Status::Error(what + ": a round-robin match has no shoot-out");
  if (f.knockout() && drawn && !r.shootout) {
    return Status::Error(what + ": a knockout match drawn " + score(r) + " needs a shoot-out result");
  }
  if (f.knockout() && !drawn && r.shootout) {
    return Status::Error(what + ": a shoot-out only follows a draw, not " + score(r));
  }
  if (r.shootout) {
    Status s = validate_shootout(*r.shootout, def_.max_sudden_death_rounds);
    if (!s.ok()) return Status::Error(what + ": " + s.message());
  }
  results_[id] = r;
  return Status::Ok();
}

const MatchResult* Tournament::result(const std::string& id) const {
  auto it = results_.find(id);
  return it == results_.end() ? nullptr : &it->second;
}

std::vector<StandingRow> Tournament::standings(int pool) const {
  std::vector<PlayedMatch> played;
  for (int k = 0; k < 3; ++k) {
    const int i = pool * 3 + k;
    auto it = results_.find(schedule()[i].id);
    if (it == results_.end()) continue;
    const Slot& s = schedule()[i];
    played.push_back({pools_[pool].teams[s.home.b], pools_[pool].teams[s.away.b], it->second});
  }
  return pool_standings(pools_[pool], played, def_.points);
}

bool Tournament::pool_complete(int pool) const {
  for (int k = 0; k < 3; ++k) {
    if (!results_.count(schedule()[pool * 3 + k].id)) return false;
  }
  return true;
}

std::vector<std::string> Tournament::eliminated_in_pools() const {
  std::vector<std::string> out;
  for (int p = 0; p < kPoolCount; ++p) {
    if (pool_complete(p)) out.push_back(standings(p).back().team);
  }
  return out;
}

std::optional<std::string> Tournament::winner(const std::string& id) const {
  const MatchResult* r = result(id);
  if (!r) return std::nullopt;
  const Fixture f = resolve(index_of(id));
  if (r->forfeit == ForfeitBy::kBoth) return std::nullopt;
  if (r->forfeit != ForfeitBy::kNone) return r->forfeit == ForfeitBy::kHome ? f.away : f.home;
  if (r->home_goals != r->away_goals) return r->home_goals > r->away_goals ? f.home : f.away;
  if (r->shootout) return r->shootout->home_won() ? f.home : f.away;
  return std::nullopt;
}

std::optional<std::string> Tournament::loser(const std::string& id) const {
  const auto w = winner(id);
  if (!w) return std::nullopt;
  const Fixture f = resolve(index_of(id));
  return *w == f.home ? f.away : f.home;
}

std::optional<Placings> Tournament::placings() const {
  const auto champion = winner("final");
  const auto third = winner("third");
  if (!champion || !third) return std::nullopt;
  return Placings{*champion, *loser("final"), *third, *loser("third")};
}

}  // namespace legged::referee::tournament
