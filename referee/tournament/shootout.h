// The penalty shoot-out that decides a drawn knockout match.
//
// Contract:
//   run_shootout(kick, max_sudden_death_rounds, lot) -> the kicks taken;
//       still level after the cap: the winner drawn by `lot` (recorded in
//       Shootout::by_lot), or an error when no lot is given
//   validate_shootout(s, max)                  -> Ok when `s` is exactly a
//       shoot-out the rules could have produced
// Rules: the home side kicks first in every round. Five kicks each; the
// shoot-out stops as soon as one side leads by more than the other side has
// kicks left among its five (it cannot even draw level). Level after five
// each: sudden-death rounds of one kick each, until a round ends with one
// side ahead (one scores and the other misses). Still level after
// max_sudden_death_rounds: lots (as the pool tie-break's last resort), so a
// tournament always goes on even between two sides that cannot score. The
// caller decides every kick (a striker against a goalie, or a script in
// tests) and draws the lot.
#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "common/core/status.h"

namespace legged::referee::tournament {

enum class Side { kHome, kAway };

struct Shootout {
  Shootout() = default;
  Shootout(std::vector<bool> home, std::vector<bool> away, std::optional<Side> lot = std::nullopt)
      : home_kicks(std::move(home)), away_kicks(std::move(away)), by_lot(lot) {}
  std::vector<bool> home_kicks;  // true = goal, in order
  std::vector<bool> away_kicks;
  std::optional<Side> by_lot;    // set only when still level after the cap
  int home_goals() const;
  int away_goals() const;
  bool home_won() const { return home_goals() != away_goals() ? home_goals() > away_goals() : by_lot == Side::kHome; }
  bool operator==(const Shootout& o) const {
    return home_kicks == o.home_kicks && away_kicks == o.away_kicks && by_lot == o.by_lot;
  }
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

// Draws the winner of a shoot-out still level after the cap.
using LotFn = std::function<Side()>;

Expected<Shootout> run_shootout(const KickFn& kick, int max_sudden_death_rounds = 50, const LotFn& lot = nullptr);

Status validate_shootout(const Shootout& s, int max_sudden_death_rounds = 50);

}  // namespace legged::referee::tournament
