// The live match as the view last heard it: the newest WorldTruth, the
// GameState in force, the recent referee events and each robot's newest
// RobotStatus, updated from DDS callbacks and read by the frame publisher.
//
// Threading: every on_*() is O(1) under one mutex (a sample copy; events
// are deduplicated against a set of the few hundred a match has), so a DDS
// receive thread never waits for more than another's copy. frame_if_newer()
// copies the samples out under the mutex and builds the frame text
// (frame_shape.h) outside it.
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
  void on_truth(const legged::msg::WorldTruth& truth);   // a newer tick replaces an older one
  void on_game(const legged::msg::GameState& game);      // the newest revision is kept
  void on_event(const legged::msg::RefereeEvent& event);  // "held" markers and repeats are ignored
  void on_status(const legged::msg::RobotStatus& status);  // per robot, a newer tick replaces

  // The frame of the newest state when anything changed since *seen (the
  // version it last returned; 0 at first), and *seen updated; else nullopt.
  std::optional<std::string> frame_if_newer(uint64_t* seen);
  // The newest truth tick heard (-1: none).
  int64_t tick() const;

 private:
  mutable std::mutex mu_;
  uint64_t version_ = 0;
  std::optional<legged::msg::WorldTruth> truth_;
  std::optional<legged::msg::GameState> game_;
  std::deque<legged::msg::RefereeEvent> events_;  // at most kFrameEvents, oldest first
  std::set<std::string> event_keys_;
  std::array<std::optional<legged::msg::RobotStatus>, kRobots> statuses_;
  ClockContext clock_;
};

}  // namespace legged::launch::view
