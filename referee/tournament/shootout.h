// The penalty shoot-out that decides a drawn knockout match.
//
// Contract:
//   run_shootout(kick, max_sudden_death_rounds) -> the kicks taken, or an
//       error when sudden death runs past its cap
//   validate_shootout(s, max)                  -> Ok when `s` is exactly a
//       shoot-out the rules could have produced
// Rules: the home side kicks first in every round. Five kicks each; the
// shoot-out stops as soon as one side leads by more than the other side has
// kicks left among its five (it cannot even draw level). Level after five
// each: sudden-death rounds of one kick each, until a round ends with one
// side ahead (one scores and the other misses). The caller decides every
// kick (a striker against a goalie, or a script in tests).
#pragma once

#include <functional>
#include <vector>

#include "common/core/status.h"

namespace legged::referee::tournament {

enum class Side { kHome, kAway };

struct Shootout {
  std::vector<bool> home_kicks;  // true = goal, in order
  std::vector<bool> away_kicks;
  int home_goals() const;
  int away_goals() const;
  bool home_won() const { return home_goals() > away_goals(); }
  bool operator==(const Shootout& o) const { return home_kicks == o.home_kicks && away_kicks == o.away_kicks; }
};

inline constexpr int kShootoutKicks = 5;

struct Kick {
  Side side = Side::kHome;
  int number = 1;  // this side's kick, 1-based (6 on is sudden death)
  bool sudden_death = false;
};

// Returns true when the kick is a goal.
using KickFn = std::function<bool(const Kick&)>;

// The stopping rule: true once the shoot-out is over given goals and kicks
// taken so far (home kicks first in each round, so home_taken is
// away_taken or away_taken + 1).
bool shootout_decided(int home_goals, int home_taken, int away_goals, int away_taken);

Expected<Shootout> run_shootout(const KickFn& kick, int max_sudden_death_rounds = 50);

Status validate_shootout(const Shootout& s, int max_sudden_death_rounds = 50);

}  // namespace legged::referee::tournament
