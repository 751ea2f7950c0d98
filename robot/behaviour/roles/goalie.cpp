#include "robot/behaviour/roles/goalie.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/roles/role_common.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/get_behind_ball.h"
#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::roles {
namespace {

using teamcomm::Intention;
using teamcomm::Role;

double triangle(int64_t tick, int period) {
  const int64_t p = ((tick % period) + period) % period;
  return 1.0 - 4.0 * std::abs(static_cast<double>(p) / period - 0.5);  // [-1, 1]
}

}  // namespace

bool in_goalie_attack_region(const Vec2& robot_team, const Vec2& ball_team, const Vec2& own_goal_team) {
  const Vec2 from_ball = robot_team - ball_team;
  const double a = from_ball.angle_rad();
  // Region 1: the 120-degree wedge toward the own goal line (-x).
  if (std::abs(normalize_angle_rad(a - kPi)) <= deg_to_rad(60.0)) return true;
  // Region 2: the 60-degree wedge toward the defended goal's centre.
  const double to_goal = (own_goal_team - ball_team).angle_rad();
  return std::abs(normalize_angle_rad(a - to_goal)) <= deg_to_rad(30.0);
}

Goalie::Goalie(RobotId id, const FieldModel& field, const skills::SkillContext& ctx)
    : id_(id), field_(field), ctx_(ctx) {}

bool Goalie::in_own_penalty_region(const Vec2& team_m) const {
  const FieldDef& d = field_.def();
  return team_m.x <= -field_.half_length_m() + d.penalty_depth_m && std::abs(team_m.y) <= d.penalty_width_m / 2.0;
}

BehaviourOutput Goalie::decide(const WorldState& world, const BehaviourInputs& in) {
  if (!may_play(id_, in.game)) {
    clearing_ = finding_ = false;
    kick_ = skills::KickBall();
    return stand(ctx_, Role::kGoalie);
  }
  const Vec2 goal{-field_.half_length_m(), 0.0};
  const bool have_ball = ball_usable(world);
  if (kick_.running()) return clear(world, in);
  if (!have_ball) {
    clearing_ = false;
    return find(world, in);
  }
  finding_ = false;
  const double ball_goal_m = (world.ball_team_m - goal).norm();
  if (!clearing_ && (ball_goal_m < ctx_.params.goalie_clear_start_m || in_own_penalty_region(world.ball_team_m))) {
    clearing_ = true;
  }
  if (clearing_ && ball_goal_m > ctx_.params.goalie_clear_end_m && !in_own_penalty_region(world.ball_team_m)) {
    clearing_ = false;
  }
  return clearing_ ? clear(world, in) : defend(world, in);
}

BehaviourOutput Goalie::clear(const WorldState& world, const BehaviourInputs& in) {
  BehaviourOutput out;
  out.role = Role::kGoalie;
  out.intention = Intention::kGoingForBall;
  const skills::SkillSensors sensors = sensors_of(in);
  const Vec2 aim = world.target_goal.relative_m;
  if (kick_.running()) {
    out.walk = kick_.step(world, sensors, aim, ctx_);
    if (kick_.phase() == skills::KickPhase::kDone) clearing_ = false;  // kicked: the mode ends
    if (kick_.phase() != skills::KickPhase::kAborted) {
      out.skill = Skill::kGoalieClearKick;
      out.skill_step = skills::kick_phase_name(kick_.phase());
      return out;
    }
  }
  if (!ball_usable(world)) {
    clearing_ = false;
    return find(world, in);
  }
  const Vec2 ball = world.ball.relative_m;
  const Vec2 goal{-field_.half_length_m(), 0.0};
  if (in_goalie_attack_region(world.pose_team.position(), world.ball_team_m, goal)) {
    if (kick_.phase() != skills::KickPhase::kAborted && skills::can_kick(world, aim, ctx_)) {
      kick_.start();
      out.walk = kick_.step(world, sensors, aim, ctx_);
      if (kick_.phase() != skills::KickPhase::kAborted) {
        out.skill = Skill::kGoalieClearKick;
        out.skill_step = skills::kick_phase_name(kick_.phase());
        return out;
      }
    }
    kick_ = skills::KickBall();
    out.walk = skills::bunt_ball(ball, aim, sensors, ctx_);
    out.skill = Skill::kGoalieClearBunt;
    return out;
  }
  // Reposition behind the ball, going round on the side away from the goal.
  const Vec2 goal_body = team_to_body(world, goal);
  const auto ccw = skills::plan_get_behind_ball(ball, aim, ctx_.params.behind_ball_m, ctx_.params.circle_radius_m, +1);
  const auto cw = skills::plan_get_behind_ball(ball, aim, ctx_.params.behind_ball_m, ctx_.params.circle_radius_m, -1);
  const int dir = (ccw.circling_point_m - goal_body).norm() >= (cw.circling_point_m - goal_body).norm() ? +1 : -1;
  out.walk = skills::get_behind_ball(ball, aim, ctx_.params.behind_ball_m, ctx_.params.circle_radius_m, dir, ctx_);
  skills::add_track_ball(ball, sensors, ctx_, &out.walk);
  out.walk = ctx_.limit(out.walk);
  out.skill = Skill::kGoalieClearReposition;
  return out;
}

BehaviourOutput Goalie::defend(const WorldState& world, const BehaviourInputs& in) {
  BehaviourOutput out;
  out.role = Role::kGoalie;
  out.intention = Intention::kNone;
  const Vec2 goal{-field_.half_length_m(), 0.0};
  Vec2 dir = world.ball_team_m - goal;
  if (dir.x < 0.05) dir.x = 0.05;  // a ball beside the goal: stay in front of the line
  dir = dir * (1.0 / std::max(dir.norm(), 1e-6));
  const Vec2 spot_body = team_to_body(world, goal + dir * ctx_.params.goalie_defend_radius_m);
  const Vec2 ball = world.ball.relative_m;
  WalkCommand cmd = ctx_.base_command();
  const double d = spot_body.norm();
  if (d > 0.03) {
    const double speed = std::min(d, ctx_.walk.max_forward_m_per_step);
    cmd.forward_m_per_step = spot_body.x / d * speed;
    cmd.left_m_per_step = spot_body.y / d * speed;
  }
  cmd.turn_ccw_rad_per_step = ball.angle_rad();
  const skills::HeadTarget head = skills::head_angles_for(ball, ctx_.ball_radius_m, ctx_.head);
  cmd.head_type = HeadType::kAbsolute;
  cmd.head_tilt_rad = head.tilt_rad;
  cmd.head_pan_rad = head.pan_rad + kHeadSweepRad * triangle(in.tick, kHeadSweepTicks);
  out.walk = ctx_.limit(cmd);
  out.skill = Skill::kGoalieDefend;
  return out;
}

BehaviourOutput Goalie::find(const WorldState& world, const BehaviourInputs& in) {
  BehaviourOutput out;
  out.role = Role::kGoalie;
  out.intention = Intention::kNone;
  const double heading = world.pose_team.heading_rad;
  if (!finding_) {
    finding_ = true;
    find_phase_ = FindPhase::kRotate;
    rotate_dir_ = world.pose_team.y_m > 0.0 ? -1 : +1;  // left side: clockwise (figure 15)
    rotated_rad_ = 0.0;
    last_heading_rad_ = heading;
    scan_.start(/*clockwise=*/true, skills::default_scan_rect(ctx_.head));
  }
  rotated_rad_ += std::abs(normalize_angle_rad(heading - last_heading_rad_));
  last_heading_rad_ = heading;
  WalkCommand cmd = ctx_.base_command();

  if (find_phase_ == FindPhase::kRotate) {
    if (rotated_rad_ >= 2.0 * kPi) {
      find_phase_ = FindPhase::kRetreat;
    } else {
      cmd.turn_ccw_rad_per_step = rotate_dir_ * ctx_.walk.max_turn_rad_per_step;
      cmd.head_tilt_rad = (in.tick / kHeadBobTicks) % 2 == 0 ? -0.1 : -0.7;  // short and long range
      out.walk = ctx_.limit(cmd);
      out.skill = Skill::kGoalieFindRotate;
      return out;
    }
  }
  const skills::HeadTarget head = scan_.step();
  cmd.head_type = head.head_type;
  cmd.head_tilt_rad = head.tilt_rad;
  cmd.head_pan_rad = head.pan_rad;
  const Vec2 home_body = team_to_body(world, Vec2{-field_.half_length_m() + kHomeFromLineM, 0.0});
  if (find_phase_ == FindPhase::kRetreat) {
    if (home_body.norm() < 0.08) {
      find_phase_ = FindPhase::kOscillate;
    } else {
      const double speed = std::min(home_body.norm(), ctx_.walk.max_forward_m_per_step);
      cmd.forward_m_per_step = home_body.x / home_body.norm() * speed;
      cmd.left_m_per_step = home_body.y / home_body.norm() * speed;
      cmd.turn_ccw_rad_per_step = normalize_angle_rad(0.0 - heading);  // face the target goal
      out.walk = ctx_.limit(cmd);
      out.skill = Skill::kGoalieFindRetreat;
      return out;
    }
  }
  // Oscillate the heading between -45 and +45 degrees (seed: 45..135).
  const double target = oscillate_dir_ * kOscillateRad;
  if (std::abs(normalize_angle_rad(target - heading)) < deg_to_rad(5.0)) oscillate_dir_ = -oscillate_dir_;
  cmd.turn_ccw_rad_per_step = std::clamp(normalize_angle_rad(oscillate_dir_ * kOscillateRad - heading),
                                         -0.5 * ctx_.walk.max_turn_rad_per_step, 0.5 * ctx_.walk.max_turn_rad_per_step);
  if (home_body.norm() > 0.15) {
    cmd.forward_m_per_step = home_body.x * 0.5;
    cmd.left_m_per_step = home_body.y * 0.5;
  }
  out.walk = ctx_.limit(cmd);
  out.skill = Skill::kGoalieFindOscillate;
  return out;
}

}  // namespace legged::robot::roles
