#include "launch/progress_line.h"

#include <cmath>
#include <cstdio>

namespace legged::launch {

std::string format_clock(double seconds) {
  const int s = seconds <= 0 ? 0 : static_cast<int>(std::ceil(seconds - 1e-9));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d:%02d", s / 60, s % 60);
  return buf;
}

std::string format_progress(const ProgressSample& p) {
  const GameState& g = p.game;
  char buf[256];
  const char* half = g.half == 1 ? "1st half" : "2nd half";
  std::snprintf(buf, sizeof buf, "%s %s left %-8s| %s %d - %d %s | %.0f ticks/s (%.0fx)", half,
                format_clock(g.half_remaining_s).c_str(), play_state_name(g.state), p.home_display.c_str(),
                g.teams[0].score, g.teams[1].score, p.away_display.c_str(), p.ticks_per_s, p.ticks_per_s * 0.04);
  return buf;
}

}  // namespace legged::launch
