// The Goalie (seed 8.2): find the ball, track it on the ball-goal line, clear it.
//
// REQUIRES: each tick the WorldState and the BehaviourInputs (game, sensors);
//           at construction the robot's id, the field, the SkillContext
//           (params: goalie_defend_radius_m, goalie_clear_start_m,
//           goalie_clear_end_m, kick_heading_deg).
// PROVIDES: BehaviourOutput (role kGoalie). Modes, team frame, own goal
// centre G on the own goal line:
//   - clear ("goalie.clear.*"): entered when the ball is within
//     goalie_clear_start_m of G or inside the own penalty region; left when
//     a kick has ended, the ball is lost, or it is farther than
//     goalie_clear_end_m from G. The robot may attack the ball when it
//     stands in attack region 1 (the 120-degree wedge at the ball opening
//     toward the own goal line, -x) or region 2 (the 60-degree wedge at the
//     ball opening toward G): then KickBall when can_kick(), otherwise (and
//     when the kick aborts on a heading beyond kick_heading_deg) BuntBall
//     toward the target goal. Outside both: getBehindBall, circling on the
//     side away from G.
//   - defend ("goalie.defend"): the ball usable: walk to the point
//     goalie_defend_radius_m from G toward the ball (the semicircle round
//     the goal), body turned to the ball; the head tracks the ball with a
//     pan sweep of +-kHeadSweepRad added (the ball stays in view) to catch
//     landmarks.
//   - find ("goalie.find.*"): no ball. First a full turn (2 pi of the
//     believed heading) clockwise when on the left half (team y > 0),
//     anticlockwise otherwise, the head bobbing between two tilts; then
//     walk backwards, facing the target goal, to the home point kHomeFromLineM
//     in front of G, scanning (ScanForBall); then oscillate the heading
//     between -45 and +45 degrees (the seed's 45..135), scanning.
#pragma once

#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"
#include "robot/behaviour/behaviour_output.h"
#include "robot/behaviour/skills/kick_ball.h"
#include "robot/behaviour/skills/scan_for_ball.h"
#include "robot/behaviour/skills/skill_context.h"
#include "robot/core/sensor_inputs.h"
#include "robot/localisation/world_model.h"

namespace legged::robot::roles {

constexpr double kHeadSweepRad = 0.35;
constexpr int kHeadSweepTicks = 40;
constexpr int kHeadBobTicks = 6;
constexpr double kHomeFromLineM = 0.25;
constexpr double kOscillateRad = kPi / 4.0;

// Whether a robot at robot_team may attack a ball at ball_team (the two
// wedges above); own_goal_team is G.
bool in_goalie_attack_region(const Vec2& robot_team, const Vec2& ball_team, const Vec2& own_goal_team);

class Goalie {
 public:
  Goalie(RobotId id, const FieldModel& field, const skills::SkillContext& ctx);

  BehaviourOutput decide(const WorldState& world, const BehaviourInputs& in);

 private:
  enum class FindPhase { kRotate, kRetreat, kOscillate };
  BehaviourOutput find(const WorldState& world, const BehaviourInputs& in);
  BehaviourOutput clear(const WorldState& world, const BehaviourInputs& in);
  BehaviourOutput defend(const WorldState& world, const BehaviourInputs& in);
  bool in_own_penalty_region(const Vec2& team_m) const;

  RobotId id_;
  FieldModel field_;
  skills::SkillContext ctx_;
  skills::KickBall kick_;
  skills::ScanForBall scan_;
  bool clearing_ = false;
  bool finding_ = false;
  FindPhase find_phase_ = FindPhase::kRotate;
  int rotate_dir_ = 1;
  double rotated_rad_ = 0.0;
  double last_heading_rad_ = 0.0;
  int oscillate_dir_ = 1;
};

}  // namespace legged::robot::roles
