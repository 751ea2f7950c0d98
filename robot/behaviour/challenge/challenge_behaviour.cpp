#include "robot/behaviour/challenge/challenge_behaviour.h"

#include <cmath>
#include <string>

#include "robot/behaviour/challenge/obstacle_avoidance.h"
#include "robot/behaviour/challenge/pass_receiving.h"
#include "robot/behaviour/roles/role_common.h"
#include "robot/behaviour/seed_behaviour.h"

namespace legged::robot::challenge {

ChallengeBehaviour::ChallengeBehaviour(RobotId id, const TeamWalkDef& walk, const BehaviourDef& behaviour,
                                       const RobotModel& model, const FieldModel& field, const ChallengeParams& params)
    : id_(id), field_(field), ctx_(make_skill_context(walk, behaviour, model, field)), params_(params) {}

Vec2 ChallengeBehaviour::aim_of(const WorldState& world) const {
  if (params_.aim == AimKind::kTargetGoal) {
    // The shooter's is the back of the goal (aim_behind_mouth_share 1):
    // from beside the goal line a shot at the mouth's centre runs along the
    // line, past the posts. The offset is turned into the body frame by the
    // believed heading; the goal itself is its sighting when there is one.
    const Vec2 behind_team{field_.def().goal_depth_m * params_.aim_behind_mouth_share, 0.0};
    return world.target_goal.relative_m + behind_team.rotated(-world.pose_team.heading_rad);
  }
  // The beacons level with the target goal line, either side of it: the
  // nearer one (seed 9.2.3).
  const double sign = world.attacks_yellow ? 1.0 : -1.0;
  double best = 1e18;
  Vec2 aim = world.target_goal.relative_m;
  for (size_t i = 0; i < field_.beacons().size(); ++i) {
    const Vec2 team_pos = field_.beacons()[i].position_m * sign;
    if (team_pos.x < field_.half_length_m() / 2.0) continue;
    const double d = world.beacons[i].distance_m();
    if (d < best) {
      best = d;
      aim = world.beacons[i].relative_m;
    }
  }
  return aim;
}

Vec2 ChallengeBehaviour::line_up_of(const WorldState& world) const {
  const Vec2 aim_team = world.pose_team.to_parent(aim_of(world));
  const Vec2 preferred = line_up_point(world.ball_team_m, aim_team, field_);
  const LineUpRoom room = line_up_room(field_, params_.half, -params_.half_guard_m);
  return world.pose_team.to_relative(reachable_line_up_point(world.ball_team_m, preferred, room));
}

Vec2 ChallengeBehaviour::defence_team_of(const WorldState& world) const {
  if (params_.receive_pass && world.ball.known && world.ball_team_m.x < 0.0) {
    return receiving_point_team_m(world.ball_team_m, field_, params_.receive_x_m);
  }
  return params_.defence_team_m;
}

TreeInputs ChallengeBehaviour::tree_inputs(const WorldState& world) const {
  TreeInputs t;
  t.ball_lost = !roles::ball_usable(world);
  t.robot_x_team_m = world.pose_team.x_m;
  t.ball_x_team_m = world.ball_team_m.x;
  t.halfway_x_m = 0.0;
  t.low_confidence = world.pose_confidence < params_.low_confidence;
  t.ball_distance_m = world.ball.relative_m.norm();
  t.close_m = params_.close_m;
  t.aligned = is_aligned(world.ball.relative_m, line_up_of(world), params_);
  t.stay_in_half = params_.half;
  t.confinement_margin_m = params_.confinement_margin_m;
  return t;
}

WalkCommand ChallengeBehaviour::guard_half(WalkCommand walk, const WorldState& world) const {
  if (params_.half == HalfConfinement::kAny) return walk;
  // +1: the line is ahead in +x (the back half's robot), -1: behind it.
  const double toward_line = params_.half == HalfConfinement::kBack ? 1.0 : -1.0;
  const double to_line_m = toward_line * (0.0 - world.pose_team.x_m);
  if (to_line_m > params_.half_guard_m) return walk;
  const Vec2 step_team = Vec2{walk.forward_m_per_step, walk.left_m_per_step}.rotated(world.pose_team.heading_rad);
  if (step_team.x * toward_line <= 0.0) return walk;
  const Vec2 kept = Vec2{0.0, step_team.y}.rotated(-world.pose_team.heading_rad);
  walk.forward_m_per_step = kept.x;
  walk.left_m_per_step = kept.y;
  return walk;
}

void ChallengeBehaviour::start(const SkillRun& run) {
  run_ = run;
  run_index_ = 0;
  memory_ = SkillMemory{};
}

BehaviourOutput ChallengeBehaviour::decide(const WorldState& world, const BehaviourInputs& in) {
  if (!roles::may_play(id_, in.game)) {
    run_index_ = -1;
    return roles::stand(ctx_, teamcomm::Role::kForward);
  }
  SkillInputs si;
  si.world = &world;
  si.sensors = roles::sensors_of(in);
  si.aim_m = aim_of(world);
  si.line_up_m = line_up_of(world);
  si.defence_m = roles::team_to_body(world, defence_team_of(world));
  si.ctx = &ctx_;
  si.params = &params_;
  si.field = &field_;

  // The tree is traversed every tick. A run under way goes on while the
  // tree still asks for it (its memory kept), and regardless of the tree
  // while its skill has not timed out (seed 9.2.1): the shoot run (the
  // ball leaves the view on purpose), FINDBU and FINDTURN (which end
  // themselves when the ball is seen) and GAINCONFIDENCE (looking away
  // from the ball). The collaboration's overriding rule interrupts all.
  const TreeInputs tree = tree_inputs(world);
  const SkillRun wanted = striker_tree(tree);
  const bool under_way = run_index_ >= 0;
  const bool times_out =
      under_way && (run_[0] == ChallengeSkill::kReachOut || run_[run_index_] == ChallengeSkill::kGainConfidence ||
                    run_[run_index_] == ChallengeSkill::kFindBu || run_[run_index_] == ChallengeSkill::kFindTurn);
  const bool latched = times_out && !outside_own_half(tree);
  if (!latched && !(under_way && wanted == run_)) start(wanted);

  const ChallengeSkill ran = run_[run_index_];
  const SkillStep step = step_skill(ran, si, &memory_);
  if (step.result == SkillResult::kFailed) {
    run_index_ = -1;
  } else if (step.result == SkillResult::kDone) {
    if (++run_index_ >= run_.count) {
      run_index_ = -1;
    } else {
      memory_ = SkillMemory{};
    }
  }

  BehaviourOutput out;
  out.walk = guard_half(step.walk, world);
  out.skill = Skill::kChallenge;
  out.skill_step = challenge_skill_name(ran);
  if (params_.avoid_obstacles) avoid_obstacles(ran, world, in, si, field_, ctx_, &out);
  out.role = teamcomm::Role::kForward;
  out.intention = teamcomm::Intention::kGoingForBall;
  return out;
}

}  // namespace legged::robot::challenge
