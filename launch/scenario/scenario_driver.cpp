#include "launch/scenario/scenario_driver.h"

#include <algorithm>
#include <thread>

#include "launch/supervisor.h"

namespace legged::launch::scenario {

using std::chrono::milliseconds;

// Far enough past any match's end that an ended scenario never holds again.
constexpr int64_t kUngated = 1'000'000'000;
// How long a round may keep granting ticks before the supervisor's turn.
constexpr milliseconds kRoundBudget{20};

ScenarioDriver::ScenarioDriver(const Scenario& scenario, std::unique_ptr<ScenarioProbe> probe)
    : scenario_(scenario), probe_(std::move(probe)), timeline_(scenario) {}

std::optional<Failure> ScenarioDriver::failure() const {
  if (timeline_.failure()) return timeline_.failure();
  if (timeout_) return timeout_;
  return std::nullopt;
}

void ScenarioDriver::grant(int64_t tick) {
  if (probe_->gate(tick)) {
    granted_ = tick;
    granted_at_ = Clock::now();
  }
}

void ScenarioDriver::end() {
  phase_ = Phase::kEnding;
  if (scenario_.end == EndKind::kFinish || !timeline_.passed()) {
    Action finish;
    finish.verb = "state";
    finish.args = {"finished"};
    finish.id = "scenario/end";
    probe_->send(finish);
  }
  grant(kUngated);
}

void ScenarioDriver::run_actions(const std::vector<Action>& actions, Supervisor& sup) {
  for (const Action& a : actions) {
    if (a.kind == ActionKind::kRef) {
      probe_->send(a);
      continue;
    }
    Fault f;
    f.kind = a.kind == ActionKind::kKill ? FaultKind::kKill : FaultKind::kFreeze;
    f.process = a.process;
    f.freeze_ms = a.stop_ms;
    // The supervisor's own tick is its newest GameState's, which lags the hold.
    f.origin = "scenario " + scenario_.file + ":" + std::to_string(a.line) + " (held after tick " +
               std::to_string(hold_) + ")";
    sup.inject(f);
    faults_pending_ = true;
  }
}

void ScenarioDriver::drive(Supervisor& sup) {
  const auto round_end = Clock::now() + kRoundBudget;
  if (phase_ != Phase::kEnding &&
      Clock::now() - start_ > std::chrono::duration<double>(scenario_.wall_timeout_s)) {
    Failure f = timeline_.waiting(probe_->held());
    f.message = "wall timeout after " + std::to_string(static_cast<int>(scenario_.wall_timeout_s)) + " s: " + f.message;
    timeout_ = f;
    phase_ = Phase::kEnding;
    sup.abort("scenario wall timeout", "");
    return;
  }
  probe_->poll();
  if (phase_ == Phase::kConnecting) {
    if (!probe_->referee_matched()) {
      std::this_thread::sleep_for(kRoundBudget);
      return;
    }
    run_actions(timeline_.start(), sup);
    hold_ = std::max<int64_t>(0, timeline_.next_hold());
    phase_ = Phase::kRunning;
    grant(hold_);
    return;
  }
  if (phase_ == Phase::kEnding) {
    if (Clock::now() - granted_at_ > std::chrono::seconds(1)) grant(kUngated);
    probe_->wait(kRoundBudget);
    return;
  }
  if (faults_pending_) {
    // The supervisor fired them in the step before this round.
    faults_pending_ = false;
    grant(hold_);
    return;
  }
  while (Clock::now() < round_end) {
    Snapshot snap;
    if (!probe_->snapshot(hold_, &snap)) {
      if (granted_ >= hold_ && Clock::now() - granted_at_ > std::chrono::seconds(1)) grant(hold_);
      probe_->wait(milliseconds(5));
      probe_->poll();
      continue;
    }
    const int64_t belief_tick = hold_ + 1;
    snap.belief = [this, belief_tick](RobotId id) -> std::optional<Pose2D> {
      // RobotStatus is best effort and comes as the robots finish their cycle.
      const auto deadline = Clock::now() + std::chrono::seconds(2);
      for (;;) {
        if (auto b = probe_->belief(id, belief_tick)) return b;
        if (Clock::now() > deadline) return std::nullopt;
        std::this_thread::sleep_for(milliseconds(2));
        probe_->poll();
      }
    };
    const std::vector<Action> actions = timeline_.at(snap);
    run_actions(actions, sup);
    if (timeline_.finished()) {
      end();
      return;
    }
    const int64_t next = timeline_.needs_every_tick() ? hold_ + 1 : std::max(timeline_.next_hold(), hold_ + 1);
    hold_ = next;
    if (faults_pending_) return;  // granted at the next round, after the supervisor fired them
    grant(hold_);
  }
}

}  // namespace legged::launch::scenario
