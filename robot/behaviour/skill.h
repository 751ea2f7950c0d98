// What a behaviour does in a tick (BehaviourOutput::skill), one vocabulary
// for SimpleBehaviour, the seed's roles and the challenge behaviour. Code
// compares the enumerators; the names are for monitors (RobotStatus.skill,
// match-eval and challenge --skills, traces).
//
//   kStand "stand"       not playing, paused or penalised (every behaviour)
//   SimpleBehaviour (simple_behaviour.h):
//     kSearch "search", kPush "push", kApproach "approach"
//   The Forward (roles/forward.h):
//     kForwardFindShared "forward.find.shared" ... kForwardFindScan
//     "forward.find.scan", kForwardKick "forward.kick", kForwardDribble
//     "forward.dribble", kForwardBunt "forward.bunt", kForwardGetBehind
//     "forward.getbehind", kForwardBackup "forward.backup", kForwardSupport
//     "forward.support"
//   The Goalie (roles/goalie.h):
//     kGoalieClearKick "goalie.clear.kick", kGoalieClearBunt
//     "goalie.clear.bunt", kGoalieClearReposition "goalie.clear.reposition",
//     kGoalieDefend "goalie.defend", kGoalieFindRotate "goalie.find.rotate",
//     kGoalieFindRetreat "goalie.find.retreat", kGoalieFindOscillate
//     "goalie.find.oscillate"
//   The challenge behaviour (challenge/challenge_behaviour.h):
//     kChallenge "challenge" (a skill of the decision tree's run),
//     kChallengeIrStepAway "challenge.irstepaway"
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "common/core/enum_names.h"

namespace legged::robot {

enum class Skill : uint8_t {
  kStand,
  kSearch,
  kPush,
  kApproach,
  kForwardFindShared,
  kForwardFindDefence,
  kForwardFindSpin,
  kForwardFindTurn,
  kForwardFindScan,
  kForwardKick,
  kForwardDribble,
  kForwardBunt,
  kForwardGetBehind,
  kForwardBackup,
  kForwardSupport,
  kGoalieClearKick,
  kGoalieClearBunt,
  kGoalieClearReposition,
  kGoalieDefend,
  kGoalieFindRotate,
  kGoalieFindRetreat,
  kGoalieFindOscillate,
  kChallenge,
  kChallengeIrStepAway,
};

// Every enumerator, in declaration order.
inline constexpr std::array<Skill, 24> kSkills{
    Skill::kStand,           Skill::kSearch,           Skill::kPush,
    Skill::kApproach,        Skill::kForwardFindShared, Skill::kForwardFindDefence,
    Skill::kForwardFindSpin, Skill::kForwardFindTurn,  Skill::kForwardFindScan,
    Skill::kForwardKick,     Skill::kForwardDribble,   Skill::kForwardBunt,
    Skill::kForwardGetBehind, Skill::kForwardBackup,   Skill::kForwardSupport,
    Skill::kGoalieClearKick, Skill::kGoalieClearBunt,  Skill::kGoalieClearReposition,
    Skill::kGoalieDefend,    Skill::kGoalieFindRotate, Skill::kGoalieFindRetreat,
    Skill::kGoalieFindOscillate, Skill::kChallenge,    Skill::kChallengeIrStepAway};

inline constexpr const char* skill_name(Skill s) {
  switch (s) {
    case Skill::kStand: return "stand";
    case Skill::kSearch: return "search";
    case Skill::kPush: return "push";
    case Skill::kApproach: return "approach";
    case Skill::kForwardFindShared: return "forward.find.shared";
    case Skill::kForwardFindDefence: return "forward.find.defence";
    case Skill::kForwardFindSpin: return "forward.find.spin";
    case Skill::kForwardFindTurn: return "forward.find.turn";
    case Skill::kForwardFindScan: return "forward.find.scan";
    case Skill::kForwardKick: return "forward.kick";
    case Skill::kForwardDribble: return "forward.dribble";
    case Skill::kForwardBunt: return "forward.bunt";
    case Skill::kForwardGetBehind: return "forward.getbehind";
    case Skill::kForwardBackup: return "forward.backup";
    case Skill::kForwardSupport: return "forward.support";
    case Skill::kGoalieClearKick: return "goalie.clear.kick";
    case Skill::kGoalieClearBunt: return "goalie.clear.bunt";
    case Skill::kGoalieClearReposition: return "goalie.clear.reposition";
    case Skill::kGoalieDefend: return "goalie.defend";
    case Skill::kGoalieFindRotate: return "goalie.find.rotate";
    case Skill::kGoalieFindRetreat: return "goalie.find.retreat";
    case Skill::kGoalieFindOscillate: return "goalie.find.oscillate";
    case Skill::kChallenge: return "challenge";
    case Skill::kChallengeIrStepAway: return "challenge.irstepaway";
  }
  return "?";
}

// The skill a name stands for (exact); nullopt for any other string.
inline constexpr std::optional<Skill> skill_from_name(std::string_view name) {
  return enum_from_name(kSkills, skill_name, name);
}

// SimpleBehaviour's skills that go for the ball (teamcomm::Intention::kGoingForBall).
inline constexpr bool goes_for_ball(Skill s) { return s == Skill::kPush || s == Skill::kApproach; }

}  // namespace legged::robot
