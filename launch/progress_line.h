// The one progress line of a running match: simulated clock, score, ticks
// per second and speed-up. Pure formatting, so it is tested directly.
#pragma once

#include <string>

#include "common/core/game_state.h"

namespace legged::launch {

struct ProgressSample {
  GameState game;
  std::string home_display;   // e.g. "UNSW United"
  std::string away_display;
  double ticks_per_s = 0.0;   // measured over the last second or so
};

// e.g. "1st half  07:12 left  playing | UNSW United 2 - 1 CM Pack'00 | 1130 ticks/s (45x)"
std::string format_progress(const ProgressSample& p);

// Clock text m:ss for seconds (rounded up, never negative).
std::string format_clock(double seconds);

}  // namespace legged::launch
