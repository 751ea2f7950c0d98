#include "robot/behaviour/challenge/challenge_skill.h"

namespace legged::robot::challenge {

const char* challenge_skill_name(ChallengeSkill s) {
  switch (s) {
    case ChallengeSkill::kPosDefense:
      return "posdefense";
    case ChallengeSkill::kFindBu:
      return "findbu";
    case ChallengeSkill::kFindTurn:
      return "findturn";
    case ChallengeSkill::kGainConfidence:
      return "gainconfidence";
    case ChallengeSkill::kReachOut:
      return "reachout";
    case ChallengeSkill::kTouchChest:
      return "touchchest";
    case ChallengeSkill::kChinWalk:
      return "chinwalk";
    case ChallengeSkill::kShoot:
      return "shoot";
    case ChallengeSkill::kAlign:
      return "align";
    case ChallengeSkill::kGoSide:
      return "goside";
    case ChallengeSkill::kGoBehind:
      return "gobehind";
  }
  return "unknown";
}

bool SkillRun::operator==(const SkillRun& o) const {
  if (count != o.count) return false;
  for (int i = 0; i < count; ++i) {
    if ((*this)[i] != o[i]) return false;
  }
  return true;
}

SkillRun run_of(ChallengeSkill s) {
  SkillRun r;
  r.skills[0] = s;
  r.count = 1;
  return r;
}

SkillRun run_of(ChallengeSkill a, ChallengeSkill b, ChallengeSkill c) {
  SkillRun r;
  r.skills = {a, b, c, c};
  r.count = 3;
  return r;
}

SkillRun run_of(ChallengeSkill a, ChallengeSkill b, ChallengeSkill c, ChallengeSkill d) {
  SkillRun r;
  r.skills = {a, b, c, d};
  r.count = 4;
  return r;
}

}  // namespace legged::robot::challenge
