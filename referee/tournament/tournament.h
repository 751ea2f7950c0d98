// The tournament as a state machine: the draw, the round robin in each pool,
// then the knockout (seed chapter 10).
//
// Contract:
//   Tournament::create(def)   draws the pools from def.seed and records the
//                             config's forfeits; errors if the def is invalid
//                             or the draw's constraints cannot be met
//   next_matches()            the matches whose teams are known and that have
//                             no result yet, in schedule order (they may be
//                             played in parallel)
//   record(id, result)        Ok, or an error naming the match and the reason
//                             (unknown id, already recorded, teams not known
//                             yet, a knockout draw without a valid shoot-out,
//                             a shoot-out where none belongs, a forfeit)
//                             The state is unchanged by a refused result.
// Match ids, 20 in all, in schedule order:
//   pool-A-1 .. pool-D-3   round robin: 1: t0 v t1, 2: t2 v t0, 3: t1 v t2
//                          (Pool::teams order); the third of each pool is out
//   qf-1: A1 v B2   qf-2: B1 v A2   qf-3: C1 v D2   qf-4: D1 v C2
//                          (first of each pool against the second of another,
//                          seed 10; pool-mates land in opposite halves, so
//                          they can meet again only in the final)
//   sf-1: W qf-1 v W qf-3  sf-2: W qf-2 v W qf-4
//   third: L sf-1 v L sf-2 final: W sf-1 v W sf-2
// A quarter-final becomes playable when both its pools are complete, so
// work can overlap. The first-named team is the home side (kicks first in a
// shoot-out). Each match has a seed derived from the tournament seed and its
// index, so re-running a match gives the same game.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "referee/tournament/draw.h"
#include "referee/tournament/standings.h"
#include "referee/tournament/tournament_def.h"

namespace legged::referee::tournament {

enum class Stage { kPool, kQuarterFinal, kSemiFinal, kThirdPlace, kFinal };
const char* stage_name(Stage s);

inline constexpr int kMatchCount = kPoolCount * 3 + 4 + 2 + 2;

struct Fixture {
  std::string id;
  Stage stage = Stage::kPool;
  int index = 0;     // position in schedule order, 0-based
  int pool = -1;     // pool index for round-robin matches
  std::string home;  // empty while not yet known
  std::string away;
  uint64_t match_seed = 0;
  bool knockout() const { return stage != Stage::kPool; }
  bool teams_known() const { return !home.empty() && !away.empty(); }
};

struct Placings {
  std::string champion;
  std::string runner_up;
  std::string third;
  std::string fourth;
};

class Tournament {
 public:
  static Expected<Tournament> create(const TournamentDef& def);
  // With pools given instead of drawn (resume, tests). The pools must hold
  // the def's teams, kPoolSize each, with lots a permutation of the teams;
  // the separate groups are not checked.
  static Expected<Tournament> create_with_pools(const TournamentDef& def, std::vector<Pool> pools);

  const TournamentDef& def() const { return def_; }
  const std::vector<Pool>& pools() const { return pools_; }

  // All matches in schedule order; teams filled in as far as they are known.
  std::vector<Fixture> fixtures() const;
  Expected<Fixture> fixture(const std::string& id) const;
  std::vector<Fixture> next_matches() const;

  Status record(const std::string& id, const MatchResult& result);
  // Null when the match has no result yet.
  const MatchResult* result(const std::string& id) const;

  std::vector<StandingRow> standings(int pool) const;
  bool pool_complete(int pool) const;
  // The third of each complete pool.
  std::vector<std::string> eliminated_in_pools() const;

  // The winner / loser of a recorded match (goals, else the shoot-out).
  std::optional<std::string> winner(const std::string& id) const;
  std::optional<std::string> loser(const std::string& id) const;

  bool finished() const { return results_.size() == static_cast<size_t>(kMatchCount); }
  // Set once the final and the third-place play-off are recorded.
  std::optional<Placings> placings() const;

 private:
  Tournament() = default;
  int index_of(const std::string& id) const;
  Fixture resolve(int index) const;
  std::vector<std::string> waiting_for(int index) const;
  std::optional<std::string> source_team(int index, bool home) const;

  TournamentDef def_;
  std::vector<Pool> pools_;
  std::map<std::string, MatchResult> results_;
};

// The seed of match `index` of a tournament with seed `tournament_seed`.
uint64_t match_seed(uint64_t tournament_seed, int index);

}  // namespace legged::referee::tournament
