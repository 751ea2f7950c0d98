// One tournament match refereed in a thread of the tournament referee:
// run_referee_node() (the single-match referee, unchanged, on the match's
// own domain with its own participant) and then finish_fixture() (the
// result file, a shoot-out when a knockout match is drawn).
//
// Threading: start() runs the match in a new thread; live(), done() and
// outcome() may be called from any thread at any time; join() (also the
// destructor) waits for the thread. The thread ends at the final whistle,
// on a failure (no world within the referee's start timeout, a silent
// world for its --peer-timeout-s), or on dds::shutdown_requested().
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "referee/app/referee_node.h"
#include "referee/app/tournament/fixture_result.h"
#include "referee/app/tournament/tournament_state_msg.h"

namespace legged::referee {

class FixtureReferee {
 public:
  FixtureReferee(RefereeNodeOptions match, tournament::Fixture fixture, FixtureResultSetup result_setup,
                 TournamentFiles files, int attempt);
  ~FixtureReferee();
  FixtureReferee(const FixtureReferee&) = delete;
  FixtureReferee& operator=(const FixtureReferee&) = delete;

  void start();
  void join();

  const tournament::Fixture& fixture() const { return fixture_; }
  int attempt() const { return attempt_; }
  int domain() const { return match_.domain_id; }
  // The match as its referee last decided it (status scheduled until the
  // first tick, then playing).
  MatchLive live() const;
  bool done() const { return done_.load(); }
  // Once done(): the recorded result, or why the match failed.
  Expected<tournament::MatchResult> outcome() const;

 private:
  void run();

  RefereeNodeOptions match_;
  tournament::Fixture fixture_;
  FixtureResultSetup result_setup_;
  TournamentFiles files_;
  int attempt_ = 1;
  std::thread thread_;
  std::atomic<bool> done_{false};
  mutable std::mutex mu_;
  MatchLive live_;
  std::optional<Expected<tournament::MatchResult>> outcome_;
};

}  // namespace legged::referee
