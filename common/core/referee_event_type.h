// The kinds of RefereeEvent (idl/referee.idl: the string `type`), one
// vocabulary for the referee, the launcher, the live view, the logs and the
// eval tools. The wire, the result files and the match logs carry the names
// below; code compares the enumerators.
//
// The referee's own decisions (referee/rules/referee_core.h, GameEvent):
//   kKickoff "kickoff"            kGoal "goal"
//   kHalfTime "half_time"         kSecondHalf "second_half"
//   kFinished "finished"          kRobotInactive "robot_inactive"
//   kRobotActive "robot_active"   kDropball "dropball"
//   kPenalized "penalized"        kUnpenalized "unpenalized"
//   kRobotsSeparated "robots_separated"
//   kPaused "paused"              kResumed "resumed"
//   kState "state"                kRobotLost "robot_lost"
//   kRobotReturned "robot_returned"
//   kPlaced "placed"
// Answers to a RefereeCommand (under its command id):
//   kApplied "applied"            kRejected "rejected"
// A gated referee's marker (referee/app/tick_gate.h):
//   kHeld "held"
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "common/core/enum_names.h"

namespace legged {

enum class RefereeEventType : uint8_t {
  kKickoff,
  kGoal,
  kHalfTime,
  kSecondHalf,
  kFinished,
  kRobotInactive,
  kRobotActive,
  kDropball,
  kPenalized,
  kUnpenalized,
  kRobotsSeparated,
  kPaused,
  kResumed,
  kState,
  kRobotLost,
  kRobotReturned,
  kPlaced,
  kApplied,
  kRejected,
  kHeld,
};

// Every enumerator, in declaration order.
inline constexpr std::array<RefereeEventType, 20> kRefereeEventTypes{
    RefereeEventType::kKickoff,       RefereeEventType::kGoal,           RefereeEventType::kHalfTime,
    RefereeEventType::kSecondHalf,    RefereeEventType::kFinished,       RefereeEventType::kRobotInactive,
    RefereeEventType::kRobotActive,   RefereeEventType::kDropball,       RefereeEventType::kPenalized,
    RefereeEventType::kUnpenalized,   RefereeEventType::kRobotsSeparated, RefereeEventType::kPaused,
    RefereeEventType::kResumed,       RefereeEventType::kState,          RefereeEventType::kRobotLost,
    RefereeEventType::kRobotReturned, RefereeEventType::kPlaced,         RefereeEventType::kApplied,
    RefereeEventType::kRejected,      RefereeEventType::kHeld};

// The name on the wire and in the result and log files (at most 32
// characters, the IDL bound).
inline constexpr const char* referee_event_type_name(RefereeEventType t) {
  switch (t) {
    case RefereeEventType::kKickoff: return "kickoff";
    case RefereeEventType::kGoal: return "goal";
    case RefereeEventType::kHalfTime: return "half_time";
    case RefereeEventType::kSecondHalf: return "second_half";
    case RefereeEventType::kFinished: return "finished";
    case RefereeEventType::kRobotInactive: return "robot_inactive";
    case RefereeEventType::kRobotActive: return "robot_active";
    case RefereeEventType::kDropball: return "dropball";
    case RefereeEventType::kPenalized: return "penalized";
    case RefereeEventType::kUnpenalized: return "unpenalized";
    case RefereeEventType::kRobotsSeparated: return "robots_separated";
    case RefereeEventType::kPaused: return "paused";
    case RefereeEventType::kResumed: return "resumed";
    case RefereeEventType::kState: return "state";
    case RefereeEventType::kRobotLost: return "robot_lost";
    case RefereeEventType::kRobotReturned: return "robot_returned";
    case RefereeEventType::kPlaced: return "placed";
    case RefereeEventType::kApplied: return "applied";
    case RefereeEventType::kRejected: return "rejected";
    case RefereeEventType::kHeld: return "held";
  }
  return "?";
}

// The kind a name stands for (exact, case-sensitive); nullopt for any other
// string.
inline constexpr std::optional<RefereeEventType> referee_event_type_from_name(std::string_view name) {
  return enum_from_name(kRefereeEventTypes, referee_event_type_name, name);
}

// The answer to a command: kApplied or kRejected.
inline constexpr RefereeEventType answer_event_type(bool applied) {
  return applied ? RefereeEventType::kApplied : RefereeEventType::kRejected;
}

}  // namespace legged
