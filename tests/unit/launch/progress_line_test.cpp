#include "launch/progress_line.h"

#include <gtest/gtest.h>

namespace legged::launch {
namespace {

TEST(ProgressLine, ShowsHalfClockScoreAndRate) {
  ProgressSample p;
  p.game.half = 2;
  p.game.half_remaining_s = 432.01;
  p.game.state = PlayState::kPlaying;
  p.game.teams[0].score = 2;
  p.game.teams[1].score = 1;
  p.home_display = "UNSW United";
  p.away_display = "CM Pack'00";
  p.ticks_per_s = 1130;
  EXPECT_EQ(format_progress(p), "2nd half 07:13 left playing | UNSW United 2 - 1 CM Pack'00 | 1130 ticks/s (45x)");
}

TEST(ProgressLine, ClockRoundsUpAndNeverGoesNegative) {
  EXPECT_EQ(format_clock(600), "10:00");
  EXPECT_EQ(format_clock(59.2), "01:00");
  EXPECT_EQ(format_clock(-1), "00:00");
}

}  // namespace
}  // namespace legged::launch
