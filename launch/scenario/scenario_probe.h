// The scenario driver's DDS participant: it reads what a scenario checks
// (GameState, RefereeEvents, WorldTruth, WorldControl's TICK_DONE, every
// robot's RobotStatus) and writes RefereeCommands: the actions and the
// gates of a gated referee (referee/app/tick_gate.h), on one writer, so
// the referee receives them in the order they were sent.
//
// snapshot(T) assembles the match as left after tick T once everything of
// it has arrived: the "held" marker for T (so every event of ticks <= T is
// in), the GameState of the revision TICK_DONE(T) names, and
// WorldTruth(T + 1). Robot beliefs are those of RobotStatus(T + 1).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/core/status.h"
#include "launch/match_result.h"
#include "launch/scenario/scenario_conditions.h"
#include "launch/scenario/scenario_def.h"

namespace legged::launch::scenario {

class ScenarioProbe {
 public:
  static Expected<std::unique_ptr<ScenarioProbe>> create(int domain_id, const std::string& dds_profile);
  ~ScenarioProbe();

  // Takes every new sample.
  void poll();
  // Blocks up to `timeout` for a new RefereeEvent or WorldTruth.
  void wait(std::chrono::milliseconds timeout);
  // Whether a referee reads our commands.
  bool referee_matched() const;

  // A `legged ref` action as a RefereeCommand; false when DDS refused it.
  bool send(const Action& a);
  // Grants the referee every tick up to `tick` (id "<prefix>gate/<tick>").
  bool gate(int64_t tick);
  // The newest tick the referee has said it holds after (-1: none).
  int64_t held() const { return held_; }

  // The snapshot of tick `tick` (<= held()); false while part of it has not
  // arrived yet.
  bool snapshot(int64_t tick, Snapshot* out);
  // Every RefereeEvent seen (held markers excepted), once each, in arrival order.
  const std::vector<SeenEvent>& events() const { return events_; }
  // Whether RobotStatus(tick) of `id` has arrived; its belief pose.
  std::optional<Pose2D> belief(RobotId id, int64_t tick) const;

 private:
  struct Impl;
  explicit ScenarioProbe(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::vector<SeenEvent> events_;
  std::set<std::string> event_keys_;
  int64_t held_ = -1;
};

}  // namespace legged::launch::scenario
