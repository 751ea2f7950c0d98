// Watches a running match over DDS (a read-only participant, apart from
// the referee commands the supervisor sends) and keeps the one progress
// line up to date: on a terminal it is redrawn in place at most ten times
// a second; otherwise a plain line is printed every few seconds. A monitor
// that cannot join the domain only loses the progress line and the
// monitor's record, never the match.
//
// It keeps the newest GameState (by tick) and every RefereeEvent seen
// (reliable, transient local: the referee's decisions and its answers to
// commands), once each: a resumed referee that publishes an event again is
// not counted twice. An event whose type is not a RefereeEventType name is
// dropped, with one note per such name.
#pragma once

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "common/core/game_state.h"
#include "launch/match_result.h"

namespace legged::launch {

class MatchMonitor {
 public:
  MatchMonitor(int domain_id, const std::string& dds_profile, std::string home_display, std::string away_display,
               double total_play_s, bool show);
  ~MatchMonitor();

  void poll();          // takes new GameStates and RefereeEvents, redraws when due
  void finish_line();   // ends the progress line (newline on a terminal)
  // Prints `line` on stderr without mangling the progress line.
  void note(const std::string& line);
  const GameState& latest() const { return latest_; }
  bool seen_game() const { return latest_.revision != 0; }
  const std::vector<SeenEvent>& events() const { return events_; }

  // Publishes a RefereeCommand (RefereeCommand topic: reliable, volatile).
  // False, nothing sent, while no referee's reader is matched (a command
  // written then would be lost) or when DDS refuses it; the caller resends.
  bool send_command(const std::string& command_id, const std::string& verb, const std::vector<std::string>& args,
                    const std::string& reason);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  GameState latest_;
  std::vector<SeenEvent> events_;
  std::set<std::string> event_keys_;
  std::set<std::string> unknown_types_;  // RefereeEvent types outside the vocabulary, noted once each
};

}  // namespace legged::launch
