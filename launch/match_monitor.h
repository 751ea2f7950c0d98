// Watches a running match's GameState over DDS (a read-only participant)
// and keeps the one progress line up to date: on a terminal it is redrawn
// in place at most ten times a second; otherwise a plain line is printed
// every few seconds. A monitor that cannot join the domain only loses the
// progress line, never the match.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "common/core/game_state.h"

namespace legged::launch {

class MatchMonitor {
 public:
  MatchMonitor(int domain_id, const std::string& dds_profile, std::string home_display, std::string away_display,
               double total_play_s, bool show);
  ~MatchMonitor();

  void poll();          // takes new GameStates, redraws when due
  void finish_line();   // ends the progress line (newline on a terminal)
  const GameState& latest() const { return latest_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GameState latest_;
};

}  // namespace legged::launch
