// Program 2 of the seed (9.2.1), the striker challenge's decision tree, as a
// pure function of what the robot believes this tick:
//
//   1.  if (ballLost)
//   2.    if (ry < 150)  POSDEFENSE              (robot in the back half)
//   3-5.  else           FINDBU, FINDTURN, POSDEFENSE
//   6.  else
//   7.    if (low confidence)  GAINCONFIDENCE
//   8.    else
//   9.      if (ballDist < 30)
//   10-13.    if (aligned) REACHOUT, TOUCHCHEST, CHINWALK, SHOOT
//   14.       else         ALIGN
//   15.     else
//   16.       if (ry > by) GOSIDE                 (robot nearer the goal than the ball)
//   17.       else         GOBEHIND
//
// The seed's ry/by are lengths along the field from the own goal end in cm
// (150 = the halfway line); here they are team-frame x (metres, 0 = the
// halfway line, +x toward the target goal), so "ry < 150" reads
// robot_x_team_m < halfway_x_m. The collaboration challenge adds one
// overriding rule before line 1 (seed 9.2.3): a robot estimated outside its
// own half, or seeing the ball in the other half, goes back to its
// defensive position (TreeInputs::stay_in_half). Ours: with low pose
// confidence it first looks for beacons (GAINCONFIDENCE), since both the
// offside estimate and the walk home stand on the pose.
//
// REQUIRES: TreeInputs filled from the WorldState (ChallengeBehaviour does).
// PROVIDES: the SkillRun of the leaf. Pure, total, no state.
#pragma once

#include "robot/behaviour/challenge/challenge_skill.h"

namespace legged::robot::challenge {

// Which half a robot must stay in (collaboration); kAny for the striker.
enum class HalfConfinement { kAny, kBack, kFront };

struct TreeInputs {
  bool ball_lost = true;
  double robot_x_team_m = 0.0;
  double ball_x_team_m = 0.0;  // valid unless ball_lost
  double halfway_x_m = 0.0;    // the "150 cm" of line 2 (team frame)
  bool low_confidence = false;
  double ball_distance_m = 1e9;
  double close_m = 0.30;  // the "30 cm" of line 9
  bool aligned = false;   // line 10
  HalfConfinement stay_in_half = HalfConfinement::kAny;
  double confinement_margin_m = 0.0;  // how far over the line counts as outside
};

SkillRun striker_tree(const TreeInputs& in);

// Whether the collaboration's overriding rule sends the robot home.
bool outside_own_half(const TreeInputs& in);

}  // namespace legged::robot::challenge
