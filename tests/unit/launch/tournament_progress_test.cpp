// The tournament's progress bar and ETA (tournament_progress.h).
#include "launch/tournament/tournament_progress.h"

#include <gtest/gtest.h>

namespace legged::launch {
namespace {

TEST(TournamentProgress, EtaIsThisRunsRateTimesTheMatchesLeft) {
  TournamentProgressSample s;
  s.total = 19;
  s.done = 9;  // 4 before this run
  s.done_this_run = 5;
  s.elapsed_s = 100.0;  // 20 s a match
  EXPECT_DOUBLE_EQ(eta_seconds(s), 200.0);
  s.done_this_run = 0;
  EXPECT_LT(eta_seconds(s), 0.0);
}

TEST(TournamentProgress, BarShowsCountsTimesAndRunningMatches) {
  TournamentProgressSample s;
  s.total = 20;
  s.done = 10;
  s.done_this_run = 10;
  s.elapsed_s = 75.0;
  s.running = {"qf-1", "qf-2"};
  EXPECT_EQ(format_tournament_bar(s, 10), "[#####.....] 10/20  elapsed 1:15  ETA 1:15 | playing qf-1, qf-2");
}

TEST(TournamentProgress, DurationFormats) {
  EXPECT_EQ(format_duration(-1.0), "--:--");
  EXPECT_EQ(format_duration(59.6), "1:00");
  EXPECT_EQ(format_duration(3725.0), "1:02:05");
}

}  // namespace
}  // namespace legged::launch
