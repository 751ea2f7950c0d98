#include "launch/tournament/tournament_progress.h"

#include <cmath>
#include <cstdio>

namespace legged::launch {

double eta_seconds(const TournamentProgressSample& s) {
  if (s.done_this_run <= 0 || s.elapsed_s <= 0.0) return -1.0;
  const int left = s.total - s.done;
  if (left <= 0) return 0.0;
  return s.elapsed_s / s.done_this_run * left;
}

std::string format_duration(double seconds) {
  if (seconds < 0.0) return "--:--";
  const long total = std::lround(seconds);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", total / 60, total % 60);
  }
  return buf;
}

std::string format_tournament_bar(const TournamentProgressSample& s, int bar_width) {
  const int filled = s.total > 0 ? s.done * bar_width / s.total : 0;
  std::string bar = "[";
  for (int i = 0; i < bar_width; ++i) bar += i < filled ? '#' : '.';
  bar += "]";
  char counts[64];
  std::snprintf(counts, sizeof counts, " %2d/%d", s.done, s.total);
  std::string line =
      bar + counts + "  elapsed " + format_duration(s.elapsed_s) + "  ETA " + format_duration(eta_seconds(s));
  if (!s.running.empty()) {
    line += " | playing ";
    for (size_t i = 0; i < s.running.size(); ++i) line += (i ? ", " : "") + s.running[i];
  }
  return line;
}

void TournamentProgress::clear_line() {
  if (bar_drawn_) std::fputs("\r\033[K", stderr);
  bar_drawn_ = false;
}

void TournamentProgress::tick(const TournamentProgressSample& s, double now_s) {
  if (!show_ || !interactive_) return;
  if (last_draw_s_ >= 0.0 && now_s - last_draw_s_ < 0.25) return;
  last_draw_s_ = now_s;
  std::fprintf(stderr, "\r\033[K%s", format_tournament_bar(s).c_str());
  std::fflush(stderr);
  bar_drawn_ = true;
}

void TournamentProgress::match_done(const TournamentProgressSample& s, const std::string& line) {
  if (!show_) return;
  clear_line();
  std::fprintf(stderr, "tournament: [%d/%d] %s  elapsed %s  ETA %s\n", s.done, s.total, line.c_str(),
               format_duration(s.elapsed_s).c_str(), format_duration(eta_seconds(s)).c_str());
  std::fflush(stderr);
  last_draw_s_ = -1.0;
}

void TournamentProgress::note(const std::string& line) {
  if (!show_) return;
  clear_line();
  std::fprintf(stderr, "tournament: %s\n", line.c_str());
  std::fflush(stderr);
}

void TournamentProgress::finish() { clear_line(); }

}  // namespace legged::launch
