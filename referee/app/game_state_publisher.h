// How the referee puts its decisions on the wire: WorldControls with
// consecutive sequence numbers (1, 2, 3, ... per match), the GameState when
// it changes (ignoring the clock) or a simulated second after the last one,
// each with the next revision, and a TICK_DONE control ending each tick.
//
// Replay: with set_live(false) the publisher numbers and remembers exactly
// what it would publish but writes nothing, so a referee rebuilt from its
// journal ends with the same seq, revision and recent GameStates as the one
// that died. It remembers the controls of the last tick (TICK_DONE
// included) and the last kRecentStates GameStates, and republish_*() sends
// them again with their original numbers: readers drop what they already
// hold (the world by seq, robots by revision).
//
// Not thread-safe: used from the referee's main thread only. The sink is
// borrowed and must outlive the publisher: the referee process's writes to
// DDS, the in-process match (engine/) hands the samples straight on.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "common/core/game_state.h"
#include "game.h"
#include "referee/rules/referee_core.h"
#include "world.h"

namespace legged::referee {

// Where the referee's samples go. Each write returns false when the
// sample could not be sent (the caller reports it; nothing is retried).
class DecisionSink {
 public:
  virtual ~DecisionSink() = default;
  virtual bool write(const legged::msg::GameState& m) = 0;
  virtual bool write(const legged::msg::WorldControl& m) = 0;
};

class GameStatePublisher {
 public:
  static constexpr int64_t kClockRefreshTicks = 25;
  // As many as the GameState topic's history keeps (configs/dds/*.xml).
  static constexpr size_t kRecentStates = 8;

  explicit GameStatePublisher(DecisionSink& sink) : sink_(sink) {}

  void set_live(bool live) { live_ = live; }

  // Starts the controls of `tick` (forgets the previous tick's).
  void begin_tick() { last_tick_controls_.clear(); }
  bool control(const ControlRequest& c, int64_t tick);
  bool tick_done(int64_t tick);
  bool maybe_publish_state(const GameState& g, int64_t tick);
  bool publish_state(GameState g, int64_t tick);

  // Sends the last tick's controls and TICK_DONE again, with their seqs.
  bool republish_last_tick();
  // Sends the recent GameStates again, oldest first, with their revisions.
  bool republish_recent_states();

  uint32_t seq() const { return seq_; }
  uint32_t revision() const { return revision_; }

 private:
  bool send_control(const legged::msg::WorldControl& m);
  static bool same_except_clock(const GameState& a, const GameState& b);

  DecisionSink& sink_;
  bool live_ = true;
  uint32_t seq_ = 0;
  uint32_t revision_ = 0;
  int64_t last_published_tick_ = -1;
  GameState last_;
  std::vector<legged::msg::WorldControl> last_tick_controls_;
  std::deque<legged::msg::GameState> recent_states_;
};

}  // namespace legged::referee
