#include "referee/tournament/shootout.h"

#include <algorithm>
#include <string>

namespace legged::referee::tournament {

int Shootout::home_goals() const { return static_cast<int>(std::count(home_kicks.begin(), home_kicks.end(), true)); }
int Shootout::away_goals() const { return static_cast<int>(std::count(away_kicks.begin(), away_kicks.end(), true)); }

bool shootout_decided(int home_goals, int home_taken, int away_goals, int away_taken) {
  int home_left = 0;
  int away_left = 0;
  if (home_taken <= kShootoutKicks && away_taken <= kShootoutKicks) {
    home_left = kShootoutKicks - home_taken;
    away_left = kShootoutKicks - away_taken;
  } else {
    // Sudden death: the only kick owed is the away reply in this round.
    away_left = home_taken - away_taken;
  }
  return home_goals > away_goals + away_left || away_goals > home_goals + home_left;
}

Expected<Shootout> run_shootout(const KickFn& kick, int max_sudden_death_rounds, const LotFn& lot) {
  Shootout s;
  int home = 0;
  int away = 0;
  const int max_kicks = kShootoutKicks + max_sudden_death_rounds;
  while (!shootout_decided(home, static_cast<int>(s.home_kicks.size()), away, static_cast<int>(s.away_kicks.size()))) {
    const bool home_turn = s.home_kicks.size() == s.away_kicks.size();
    if (home_turn && static_cast<int>(s.home_kicks.size()) >= max_kicks) {
      if (!lot) {
        return Status::Error("shoot-out: still level after " + std::to_string(max_sudden_death_rounds) +
                             " sudden-death rounds");
      }
      s.by_lot = lot();
      return s;
    }
    std::vector<bool>& kicks = home_turn ? s.home_kicks : s.away_kicks;
    Kick k;
    k.side = home_turn ? Side::kHome : Side::kAway;
    k.number = static_cast<int>(kicks.size()) + 1;
    k.sudden_death = k.number > kShootoutKicks;
    const bool goal = kick(k);
    kicks.push_back(goal);
    (home_turn ? home : away) += goal ? 1 : 0;
  }
  return s;
}

Status validate_shootout(const Shootout& s, int max_sudden_death_rounds) {
  size_t home_next = 0;
  size_t away_next = 0;
  bool ran_out = false;
  bool lot_drawn = false;
  // The recorded lot, if any, stands in for the draw; a level shoot-out
  // without one stays an error.
  const LotFn recorded_lot = s.by_lot ? LotFn([&] {
    lot_drawn = true;
    return *s.by_lot;
  })
                                      : LotFn();
  auto replay = run_shootout(
      [&](const Kick& k) {
        auto& kicks = k.side == Side::kHome ? s.home_kicks : s.away_kicks;
        size_t& next = k.side == Side::kHome ? home_next : away_next;
        if (next >= kicks.size()) {
          ran_out = true;
          return false;
        }
        return static_cast<bool>(kicks[next++]);
      },
      max_sudden_death_rounds, recorded_lot);
  const std::string tally = " (home " + std::to_string(s.home_goals()) + "/" + std::to_string(s.home_kicks.size()) +
                            ", away " + std::to_string(s.away_goals()) + "/" + std::to_string(s.away_kicks.size()) +
                            " kicks)";
  if (ran_out) return Status::Error("shoot-out: not decided by the kicks given" + tally);
  if (!replay) return replay.status();
  if (s.by_lot && !lot_drawn) return Status::Error("shoot-out: a lot is recorded but the kicks decided it" + tally);
  if (home_next != s.home_kicks.size() || away_next != s.away_kicks.size()) {
    return Status::Error("shoot-out: kicks continue after the shoot-out was decided at home " +
                         std::to_string(replay->home_goals()) + "/" + std::to_string(replay->home_kicks.size()) +
                         ", away " + std::to_string(replay->away_goals()) + "/" +
                         std::to_string(replay->away_kicks.size()) + tally);
  }
  return Status::Ok();
}

}  // namespace legged::referee::tournament
