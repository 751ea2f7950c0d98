// Runs one scenario's timeline against a live, gated match: the
// MatchDriver that `legged match`'s supervision loop calls (match_driver.h).
//
// Each round: takes new samples; once the referee holds after the tick
// the timeline waits for and that tick's snapshot is complete, runs the
// timeline on it, sends its actions (RefereeCommands on the probe's
// writer; kill/stop through Supervisor::inject), and grants the next
// hold. A kill or stop is fired by the supervisor before the next grant.
// When the timeline ends (passed or failed) the match is ended (`state
// finished`, or to its whistle with end: whistle) and left ungated. Past
// the scenario's wall timeout it fails and aborts the match: never a hang.
// A gate with no answer for a second is sent again (a restarted referee).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "launch/match_driver.h"
#include "launch/scenario/scenario_probe.h"
#include "launch/scenario/scenario_timeline.h"

namespace legged::launch::scenario {

class ScenarioDriver : public MatchDriver {
 public:
  using Clock = std::chrono::steady_clock;
  ScenarioDriver(const Scenario& scenario, std::unique_ptr<ScenarioProbe> probe);

  void drive(Supervisor& sup) override;

  const Timeline& timeline() const { return timeline_; }
  // The failure to report: the timeline's, or why it never finished.
  std::optional<Failure> failure() const;
  // The newest tick the referee held after.
  int64_t last_tick() const { return probe_->held(); }

 private:
  enum class Phase { kConnecting, kRunning, kEnding };
  void run_actions(const std::vector<Action>& actions, Supervisor& sup);
  void grant(int64_t tick);
  void end();

  const Scenario& scenario_;
  std::unique_ptr<ScenarioProbe> probe_;
  Timeline timeline_;
  Phase phase_ = Phase::kConnecting;
  int64_t hold_ = -1;              // the tick we wait to hold at
  int64_t granted_ = -1;
  Clock::time_point granted_at_{};
  bool faults_pending_ = false;    // injected this round: grant at the next
  Clock::time_point start_ = Clock::now();
  std::optional<Failure> timeout_;
};

}  // namespace legged::launch::scenario
