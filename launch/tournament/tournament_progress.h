// The tournament's progress on stderr (DESIGN section 9): on a terminal one
// bar redrawn in place, with the matches played, the time so far, an ETA and
// the matches now running; otherwise one plain line per finished match.
// The formatting is pure (tested directly); the printer only decides when.
#pragma once

#include <string>
#include <vector>

namespace legged::launch {

struct TournamentProgressSample {
  int done = 0;                      // matches finished so far (this run and before)
  int total = 0;                     // matches to play in the tournament (forfeits excluded)
  int done_this_run = 0;             // finished since this run started (the ETA's rate)
  double elapsed_s = 0.0;            // wall time of this run
  std::vector<std::string> running;  // match ids being played now
};

// Seconds left at this run's rate so far; negative when no rate is known yet.
double eta_seconds(const TournamentProgressSample& s);

// e.g. "[########............]  7/19  elapsed 3:12  ETA 5:40 | playing qf-1, qf-2"
std::string format_tournament_bar(const TournamentProgressSample& s, int bar_width = 20);

// "h:mm:ss" or "m:ss"; "--:--" for a negative time.
std::string format_duration(double seconds);

class TournamentProgress {
 public:
  // show false: prints nothing. interactive: stderr is a terminal.
  TournamentProgress(bool show, bool interactive) : show_(show), interactive_(interactive) {}
  // A bar refresh (terminal only; at most a few times a second).
  void tick(const TournamentProgressSample& s, double now_s);
  // A match finished: `line` says what happened, e.g. "pool-A-1 cmu 2-1 lrp".
  void match_done(const TournamentProgressSample& s, const std::string& line);
  // Ends the bar's line (terminal only).
  void finish();
  // A message that must not be overdrawn by the bar.
  void note(const std::string& line);

 private:
  void clear_line();
  bool show_;
  bool interactive_;
  bool bar_drawn_ = false;
  double last_draw_s_ = -1.0;
};

}  // namespace legged::launch
