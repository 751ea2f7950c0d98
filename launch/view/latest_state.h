// The live match as the view heard it, as frames of one tick each: the
// WorldTruth of the tick, the GameState in force at it (the newest the
// referee published at that tick or before), the referee events up to it
// and each robot's newest RobotStatus; updated from DDS callbacks and read
// by the frame publisher.
//
// The world's and the referee's samples come on independent streams, so a
// truth is shown only once the GameState in force at its tick is known to
// have been heard: a later truth names the revision in force at its own
// tick (WorldTruth.game_revision, the newest published before it), or a
// GameState of a later tick came, or the match's final GameState did. A
// GameState or event of a tick not yet shown waits. A frame is thus the
// same tick's state as the referee's log has it, a few ticks behind the
// newest truth. If what a truth waits for never comes (a sample lost),
// release_waiting() shows the newest truth with what has come of its tick
// or before; if the truths stop before the referee's last samples (the
// world ended and its last truth was lost), it can show those too.
//
// Threading: every on_*() works under one mutex: a sample copy, an insert
// into the waiting samples (linear in them: a few ticks' worth, at most
// kMaxWaiting), and events deduplicated against a set of the few hundred a
// match has; so a DDS receive thread never waits for long.
// frame_if_newer() copies the samples out under the mutex and builds the
// frame text (frame_shape.h) outside it.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "game.h"
#include "launch/view/frame_shape.h"
#include "referee.h"
#include "status.h"
#include "world.h"

namespace legged::launch::view {

class LatestState {
 public:
  void on_truth(const legged::msg::WorldTruth& truth);   // older than the shown tick: ignored
  void on_game(const legged::msg::GameState& game);      // an older revision than one heard: ignored
  void on_event(const legged::msg::RefereeEvent& event);  // "held" markers and repeats are ignored
  void on_status(const legged::msg::RobotStatus& status);  // per robot, a newer tick replaces

  // The frame of the shown state when anything changed since *seen (the
  // version it last returned; 0 at first), and *seen updated; else nullopt.
  std::optional<std::string> frame_if_newer(uint64_t* seen);
  // The newest truth tick heard (-1: none); the shown tick is at most this.
  int64_t tick() const;
  // The GameState in force at the shown tick says the match is finished.
  bool finished() const;
  // A truth, GameState or event newer than the shown tick is waiting.
  bool has_waiting() const;
  enum class Release {
    kNewestTruth,  // the newest truth heard, with the GameStates and events of its tick or before
    kEverything,   // that, and every GameState and event heard, of later ticks too
  };
  void release_waiting(Release what);

 private:
  static constexpr size_t kMaxWaiting = 256;  // truths, GameStates or events; beyond it the oldest is shown
  bool known_at_locked(size_t truth_index) const;  // the GameState in force at waiting_truths_[i] has come
  bool advance_locked();                       // shows the newest truth whose GameState is known; whether it did
  void show_locked(size_t truth_index);        // shows waiting_truths_[i], drops it and the older ones
  void apply_up_to_locked(int64_t tick);       // moves waiting GameStates and events of ticks <= tick in
  void apply_game_locked(const legged::msg::GameState& game);
  void apply_event_locked(const legged::msg::RefereeEvent& event);

  mutable std::mutex mu_;
  uint64_t version_ = 0;
  std::optional<legged::msg::WorldTruth> truth_;           // shown
  std::optional<legged::msg::GameState> game_;             // in force at the shown tick
  std::deque<legged::msg::RefereeEvent> events_;           // at most kFrameEvents, oldest first
  std::set<std::string> event_keys_;
  std::array<std::optional<legged::msg::RobotStatus>, kRobots> statuses_;
  ClockContext clock_;
  std::deque<legged::msg::WorldTruth> waiting_truths_;     // newer than truth_, tick order
  std::deque<legged::msg::GameState> waiting_games_;       // of ticks after the shown one, revision order
  std::deque<legged::msg::RefereeEvent> waiting_events_;   // of ticks after the shown one, tick order
  uint32_t newest_revision_ = 0;                           // of every GameState heard
  int64_t newest_game_tick_ = -2;
  bool final_game_heard_ = false;                          // a FINISHED GameState came
  int64_t newest_truth_tick_ = -1;
};

}  // namespace legged::launch::view
