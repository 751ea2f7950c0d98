// The world and the six robots of one tournament match (one attempt of it),
// started on the match's domain when the tournament referee schedules it
// and supervised as `legged match` supervises its own (supervisor.h: a
// process that fails is restarted, the world with --resume from its
// journal, a lost robot is reported to the match's referee). The referee of
// the match is not among them: it runs in the tournament referee.
//
// Lifecycle: start(), then step() every few tens of milliseconds. When the
// TournamentState says the match is over (or was given up for another
// attempt), end() lets the processes end by themselves for `grace` and then
// stops them; ended() says when none runs. A supervisor that gives up
// (kAborted) stops its processes at once; the tournament referee sees its
// world go silent and plays the match again or fails the tournament.
// On every ending, `logs_dir`/supervision.json records the processes and
// their restarts; after a finished match the world's journal is removed
// (as `legged match` does). Threading: one thread.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "launch/child_processes.h"
#include "launch/match_command.h"
#include "launch/match_monitor.h"
#include "launch/supervisor.h"

namespace legged::launch {

struct FixtureLaunch {
  std::string id;       // the match id, e.g. "qf-1"
  int attempt = 1;
  MatchOptions match;   // teams, seed, half, camera, domain, configs, supervision; validated
  std::string home_display, away_display;
  std::string logs_dir;
};

class FixtureProcesses {
 public:
  explicit FixtureProcesses(FixtureLaunch launch);
  ~FixtureProcesses();

  Status start();
  void step();
  // `finished`: the match ended with its final whistle (its journals go).
  void end(std::chrono::milliseconds grace, bool finished);
  // Stops its processes at the next step(), also when it was already ending.
  void stop_now();
  bool ended() const { return ended_; }
  bool aborted() const { return sup_->state() == Supervisor::State::kAborted; }
  const std::string& aborted_reason() const { return sup_->aborted_reason(); }
  const FixtureLaunch& launch() const { return launch_; }
  int domain() const { return launch_.match.domain_id; }

 private:
  void write_supervision() const;
  void remove_journals() const;

  FixtureLaunch launch_;
  ChildProcesses procs_;
  std::unique_ptr<MatchMonitor> monitor_;
  std::unique_ptr<Supervisor> sup_;
  bool ending_ = false;
  bool finished_ = false;
  bool ended_ = false;
  std::chrono::steady_clock::time_point end_by_;
};

}  // namespace legged::launch
