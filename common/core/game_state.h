// The game as the referee publishes it and the robots read it (the domain
// side of idl/game.idl). Team index 0 is red, 1 is blue.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "common/core/robot_id.h"

namespace legged {

enum class PlayState : uint8_t { kInitial = 0, kReady = 1, kSet = 2, kPlaying = 3, kFinished = 4 };

inline const char* play_state_name(PlayState s) {
  switch (s) {
    case PlayState::kInitial: return "initial";
    case PlayState::kReady: return "ready";
    case PlayState::kSet: return "set";
    case PlayState::kPlaying: return "playing";
    case PlayState::kFinished: return "finished";
  }
  return "initial";
}

struct TeamGameState {
  std::string name;                 // team config name
  int score = 0;
  bool attacks_yellow = true;       // target goal at +x
  std::array<bool, 3> penalized{};  // by player - 1
  std::array<double, 3> penalty_remaining_s{};
  std::array<bool, 3> active{{true, true, true}};
};

struct GameState {
  int64_t tick = -1;
  uint32_t revision = 0;
  PlayState state = PlayState::kInitial;
  int half = 1;
  double half_remaining_s = 0.0;
  TeamColour kickoff_team = TeamColour::kRed;
  bool paused = false;
  std::array<TeamGameState, 2> teams;
  uint32_t last_control_seq = 0;

  const TeamGameState& team(TeamColour c) const { return teams[static_cast<int>(c)]; }
  TeamGameState& team(TeamColour c) { return teams[static_cast<int>(c)]; }
};

}  // namespace legged
