// Helpers shared by the tournament tests: the shipped RoboCup 2000 def and
// playing matches with scripted or seeded results.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "common/core/rng.h"
#include "referee/tournament/tournament.h"
#include "referee/tournament/tournament_def.h"

namespace legged::referee::tournament::testing {

inline std::string shipped_config_path() {
  return std::string(LEGGED_SOURCE_DIR) + "/configs/tournaments/robocup2000.yaml";
}

inline TournamentDef shipped_def() {
  auto def = load_tournament(shipped_config_path());
  EXPECT_TRUE(def.ok()) << def.status().message();
  return def.ok() ? *def : TournamentDef{};
}

// Valid shoot-outs: home wins 4-3 after five kicks each; away wins 3-1
// after home's fourth and away's third kick (home cannot catch up).
inline Shootout home_wins_shootout() {
  return Shootout{{true, true, true, true, false}, {true, true, true, false, false}};
}
inline Shootout away_wins_shootout() { return Shootout{{true, false, false, false}, {true, true, true}}; }

// Plays every playable match with `result(fixture)` until nothing is left.
inline void play_all(Tournament* t, const std::function<MatchResult(const Fixture&)>& result) {
  for (auto next = t->next_matches(); !next.empty(); next = t->next_matches()) {
    for (const auto& f : next) {
      const Status s = t->record(f.id, result(f));
      ASSERT_TRUE(s.ok()) << s.message();
    }
  }
}

// Seeded random results: scores 0-4, knockout draws settled by a seeded
// shoot-out.
inline std::function<MatchResult(const Fixture&)> random_results(uint64_t seed) {
  return [seed](const Fixture& f) {
    RngStream rng(seed, f.match_seed);
    MatchResult r;
    r.home_goals = static_cast<int>(rng.below(5));
    r.away_goals = static_cast<int>(rng.below(5));
    if (f.knockout() && r.home_goals == r.away_goals) {
      r.shootout = *run_shootout([&](const Kick&) { return rng.bernoulli(0.6); });
    }
    return r;
  };
}

}  // namespace legged::referee::tournament::testing
