// The skills of the RoboCup 2000 challenge behaviour (seed 9.2.2), by name,
// and the ordered run of skills one leaf of the decision tree fires (the
// "decorations" on the Christmas tree's leaves, seed 9.2).
#pragma once

#include <array>
#include <cstddef>

namespace legged::robot::challenge {

enum class ChallengeSkill {
  kPosDefense,      // walk to the defensive position, head panning +-40 degrees
  kFindBu,          // back up 5 steps looking side to side
  kFindTurn,        // turn on the spot (360 degrees) toward the ball's side, head scanning
  kGainConfidence,  // stand, look at beacons, look back at the ball
  kReachOut,        // crouch into the low stance in 10 increments, tracking the ball
  kTouchChest,      // creep at the ball, head high, until it has passed under the chin
  kChinWalk,        // walk the ball to the goal, mouth resting on it
  kShoot,           // the kick (walk type 2)
  kAlign,           // circle sideways round the ball until lined up with the aim
  kGoSide,          // walk to one side of the ball (robot between ball and goal)
  kGoBehind,        // approach the ball from behind
};

const char* challenge_skill_name(ChallengeSkill s);

// At most four skills run in series (Program 2, lines 10-13).
struct SkillRun {
  std::array<ChallengeSkill, 4> skills{};
  int count = 0;
  ChallengeSkill operator[](int i) const { return skills[static_cast<std::size_t>(i)]; }
  bool operator==(const SkillRun& o) const;
};

SkillRun run_of(ChallengeSkill s);
SkillRun run_of(ChallengeSkill a, ChallengeSkill b, ChallengeSkill c);
SkillRun run_of(ChallengeSkill a, ChallengeSkill b, ChallengeSkill c, ChallengeSkill d);

}  // namespace legged::robot::challenge
