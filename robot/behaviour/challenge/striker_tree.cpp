#include "robot/behaviour/challenge/striker_tree.h"

namespace legged::robot::challenge {

bool outside_own_half(const TreeInputs& in) {
  const double m = in.confinement_margin_m;
  switch (in.stay_in_half) {
    case HalfConfinement::kAny:
      return false;
    case HalfConfinement::kBack:
      return in.robot_x_team_m > in.halfway_x_m + m || (!in.ball_lost && in.ball_x_team_m > in.halfway_x_m + m);
    case HalfConfinement::kFront:
      return in.robot_x_team_m < in.halfway_x_m - m || (!in.ball_lost && in.ball_x_team_m < in.halfway_x_m - m);
  }
  return false;
}

SkillRun striker_tree(const TreeInputs& in) {
  using S = ChallengeSkill;
  if (outside_own_half(in)) return run_of(in.low_confidence ? S::kGainConfidence : S::kPosDefense);
  if (in.ball_lost) {
    if (in.robot_x_team_m < in.halfway_x_m) return run_of(S::kPosDefense);
    return run_of(S::kFindBu, S::kFindTurn, S::kPosDefense);
  }
  if (in.low_confidence) return run_of(S::kGainConfidence);
  if (in.ball_distance_m < in.close_m) {
    if (in.aligned) return run_of(S::kReachOut, S::kTouchChest, S::kChinWalk, S::kShoot);
    return run_of(S::kAlign);
  }
  if (in.robot_x_team_m > in.ball_x_team_m) return run_of(S::kGoSide);
  return run_of(S::kGoBehind);
}

}  // namespace legged::robot::challenge
