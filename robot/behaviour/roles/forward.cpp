#include "robot/behaviour/roles/forward.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/roles/field_regions.h"
#include "robot/behaviour/roles/penalty_fence.h"
#include "robot/behaviour/roles/role_common.h"
#include "robot/behaviour/skills/bunt_ball.h"
#include "robot/behaviour/skills/get_behind_ball.h"
#include "robot/behaviour/skills/track_ball.h"

namespace legged::robot::roles {
namespace {

using teamcomm::Intention;
using teamcomm::Role;

// Walk to a point (body frame) at full speed, turning the body to face_m.
WalkCommand walk_to(const Vec2& point_m, const Vec2& face_m, const skills::SkillContext& ctx) {
  WalkCommand cmd = ctx.base_command();
  const double d = point_m.norm();
  if (d > 1e-6) {
    const double speed = std::min(d, ctx.walk.max_forward_m_per_step);
    cmd.forward_m_per_step = point_m.x / d * speed;
    cmd.left_m_per_step = point_m.y / d * speed;
  }
  cmd.turn_ccw_rad_per_step = face_m.angle_rad();
  return cmd;
}

}  // namespace

int forward_circle_dir(int region, const Vec2& ball_m, const Vec2& aim_m, const Vec2& wall_dir_body,
                       double circle_radius_m) {
  if (!is_edge_region(region)) return skills::shortest_circle_dir(ball_m, aim_m);
  // Near a wall: of the two circling points, the one farther from the wall.
  const auto ccw = skills::plan_get_behind_ball(ball_m, aim_m, 0.2, circle_radius_m, +1);
  const auto cw = skills::plan_get_behind_ball(ball_m, aim_m, 0.2, circle_radius_m, -1);
  return ccw.circling_point_m.dot(wall_dir_body) <= cw.circling_point_m.dot(wall_dir_body) ? +1 : -1;
}

Forward::Forward(RobotId id, const FieldModel& field, const skills::SkillContext& ctx)
    : id_(id), field_(field), ctx_(ctx) {}

void Forward::reset_find() {
  finding_ = false;
  turns_done_ = 0;
  turn_ticks_left_ = 0;
  scanning_ = false;
}

bool Forward::backup(const WorldState& world, const BehaviourInputs& in, WalkCommand* cmd) const {
  if (ball_usable(world) && world.ball.relative_m.norm() < ctx_.params.backoff_ignore_ball_m) return false;
  Vec2 nearest;
  double nearest_gap = 1e9;
  for (const teamcomm::TeamReport& r : in.teammates) {
    if (!team::fresh_teammate_report(r, id_, in.tick)) continue;
    const Vec2 rel = world.pose.to_relative(r.pose.position());
    const double gap = rel.norm() - kBodyLengthM;
    if (gap < nearest_gap) {
      nearest_gap = gap;
      nearest = rel;
    }
  }
  if (nearest_gap >= ctx_.params.teammate_backoff_m) return false;
  *cmd = ctx_.base_command();
  const double n = std::max(nearest.norm(), 1e-6);
  cmd->forward_m_per_step = -nearest.x / n * ctx_.walk.max_forward_m_per_step;
  cmd->left_m_per_step = -nearest.y / n * ctx_.walk.max_left_m_per_step;
  return true;
}

bool Forward::shared_ball(const WorldState& world, const BehaviourInputs& in, Vec2* ball_body_m) const {
  double best_age = kSharedBallFreshS;
  bool found = false;
  for (const teamcomm::TeamReport& r : in.teammates) {
    if (!team::fresh_teammate_report(r, id_, in.tick) || !r.ball_known) continue;
    const double age = r.ball_age_s + (in.tick - r.tick) * kTickS;
    if (age < best_age) {
      best_age = age;
      *ball_body_m = world.pose.to_relative(r.ball_m);
      found = true;
    }
  }
  return found;
}

BehaviourOutput Forward::find_ball(const WorldState& world, const BehaviourInputs& in) {
  BehaviourOutput out;
  out.role = Role::kForward;
  out.intention = Intention::kNone;
  Vec2 shared;
  if (shared_ball(world, in, &shared)) {
    out.walk = ctx_.limit(walk_to(shared * (std::max(0.0, shared.norm() - 0.3) / std::max(shared.norm(), 1e-6)),
                                  shared, ctx_));
    skills::add_track_ball(shared, sensors_of(in), ctx_, &out.walk);
    out.walk = ctx_.limit(out.walk);
    out.skill = Skill::kForwardFindShared;
    return out;
  }
  const double goal_bearing = world.target_goal.bearing_rad();
  if (!finding_) {
    finding_ = true;
    find_dir_ = goal_bearing > 0.0 ? -1 : +1;  // seed 8.1.2: positive target heading -> clockwise
    turns_done_ = 0;
    turn_ticks_left_ = 0;
    scanning_ = false;
  }
  if (!scanning_ && turn_ticks_left_ == 0) {
    scan_.start(/*clockwise=*/goal_bearing > 0.0, skills::default_scan_rect(ctx_.head));
    scanning_ = true;
  }
  WalkCommand cmd = ctx_.base_command();
  const skills::HeadTarget head = scan_.step();
  cmd.head_type = head.head_type;
  cmd.head_tilt_rad = head.tilt_rad;
  cmd.head_pan_rad = head.pan_rad;

  if (turns_done_ >= ctx_.params.find_turns) {
    const Vec2 defence = team_to_body(world, seed_cm_to_team_m(50.0, 100.0, field_));
    if (defence.norm() > 0.1) {
      WalkCommand w = walk_to(defence, defence, ctx_);
      cmd.forward_m_per_step = w.forward_m_per_step;
      cmd.left_m_per_step = w.left_m_per_step;
      cmd.turn_ccw_rad_per_step = w.turn_ccw_rad_per_step;
      out.skill = Skill::kForwardFindDefence;
    } else {
      cmd.turn_ccw_rad_per_step = find_dir_ * ctx_.walk.max_turn_rad_per_step;
      out.skill = Skill::kForwardFindSpin;
    }
    out.walk = ctx_.limit(cmd);
    return out;
  }
  // One find turn: find_turn_deg in as few whole steps as the turn limit allows.
  const double turn_rad = deg_to_rad(ctx_.params.find_turn_deg);
  const int turn_steps =
      std::max(1, static_cast<int>(std::ceil(turn_rad / std::max(ctx_.walk.max_turn_rad_per_step, 1e-6))));
  if (scanning_ && scan_.laps() >= 1) {
    scanning_ = false;
    turn_ticks_left_ = turn_steps * ctx_.ticks_per_step();
  }
  if (turn_ticks_left_ > 0) {
    cmd.turn_ccw_rad_per_step = find_dir_ * turn_rad / turn_steps;
    if (--turn_ticks_left_ == 0) ++turns_done_;
    out.skill = Skill::kForwardFindTurn;
  } else {
    out.skill = Skill::kForwardFindScan;
  }
  out.walk = ctx_.limit(cmd);
  return out;
}

BehaviourOutput Forward::charge_or_behind(const WorldState& world, const BehaviourInputs& in) {
  BehaviourOutput out;
  out.role = Role::kForward;
  out.intention = Intention::kGoingForBall;
  const skills::SkillSensors sensors = sensors_of(in);
  const Vec2 ball = world.ball.relative_m;
  const Vec2 aim = world.target_goal.relative_m;
  const int region = field_region(world.ball_team_m, field_);

  // chargeBall: the robot is behind the ball enough for this region.
  const Vec2 robot_to_ball_team = world.ball_team_m - world.pose_team.position();
  const Vec2 ball_to_goal_team = Vec2{field_.half_length_m(), 0.0} - world.ball_team_m;
  const double line_up = std::abs(normalize_angle_rad(robot_to_ball_team.angle_rad() - ball_to_goal_team.angle_rad()));
  const bool behind = region == 6 ? line_up <= deg_to_rad(ctx_.params.charge_line_up_deg)
                                  : std::abs(robot_to_ball_team.angle_rad()) <= kChargeOpenRad;
  if (world.ball.seen_now && ball.norm() < kChargeRangeM && behind) {
    const bool facing_opponents = std::abs(world.pose_team.heading_rad) < kPi / 2.0;
    const double off_target = std::abs(normalize_angle_rad(ball.angle_rad() - aim.angle_rad()));
    if (facing_opponents && ball.norm() < ctx_.params.dribble_range_m &&
        off_target < deg_to_rad(ctx_.params.dribble_heading_deg) &&
        std::abs(ball.angle_rad()) < deg_to_rad(ctx_.params.dribble_heading_deg)) {
      dribble_.start();
      out.walk = dribble_.step(world, sensors, ctx_);
      out.skill = Skill::kForwardDribble;
      out.skill_step = skills::dribble_phase_name(dribble_.phase());
      return out;
    }
    out.walk = skills::bunt_ball(ball, aim, sensors, ctx_);
    out.skill = Skill::kForwardBunt;
    return out;
  }

  // getBehindBall with the region's turning (figures 12/13).
  const Vec2 wall_team{0.0, world.ball_team_m.y >= 0.0 ? 1.0 : -1.0};
  const Vec2 wall_body = wall_team.rotated(-world.pose_team.heading_rad);
  const int dir = forward_circle_dir(region, ball, aim, wall_body, ctx_.params.circle_radius_m);
  out.walk = skills::get_behind_ball(ball, aim, ctx_.params.behind_ball_m, ctx_.params.circle_radius_m, dir, ctx_);
  skills::add_track_ball(ball, sensors, ctx_, &out.walk);
  out.walk = ctx_.limit(out.walk);
  out.skill = Skill::kForwardGetBehind;
  return out;
}

BehaviourOutput Forward::decide(const WorldState& world, const BehaviourInputs& in, const team::BallCall& call) {
  BehaviourOutput out = choose(world, in, call);
  if (out.skill != Skill::kStand && ctx_.params.penalty_fence &&
      teammate_holds_own_penalty_region(id_, in, field_, world.attacks_yellow)) {
    const WalkCommand fenced =
        fence_walk(world.pose_team, own_penalty_fence_box(field_, ctx_.params.penalty_fence_margin_m), out.walk, ctx_);
    if (fenced.forward_m_per_step != out.walk.forward_m_per_step ||
        fenced.left_m_per_step != out.walk.left_m_per_step) {
      out.walk = fenced;
      out.fenced = true;
    }
  }
  return out;
}

BehaviourOutput Forward::choose(const WorldState& world, const BehaviourInputs& in, const team::BallCall& call) {
  if (!may_play(id_, in.game)) {
    reset_find();
    kick_ = skills::KickBall();
    dribble_ = skills::DribbleBall();
    return stand(ctx_, Role::kForward);
  }
  const skills::SkillSensors sensors = sensors_of(in);
  const Vec2 aim = world.target_goal.relative_m;
  BehaviourOutput out;
  out.role = Role::kForward;
  out.intention = Intention::kGoingForBall;

  // 1. Skills under way.
  if (kick_.running()) {
    out.walk = kick_.step(world, sensors, aim, ctx_);
    if (kick_.phase() != skills::KickPhase::kAborted) {
      out.skill = Skill::kForwardKick;
      out.skill_step = skills::kick_phase_name(kick_.phase());
      return out;
    }
  }
  if (dribble_.running()) {
    out.walk = dribble_.step(world, sensors, ctx_);
    if (dribble_.phase() != skills::DribblePhase::kAborted) {
      out.skill = Skill::kForwardDribble;
      out.skill_step = skills::dribble_phase_name(dribble_.phase());
      return out;
    }
  }

  // 2. Back up from a teammate too close.
  if (backup(world, in, &out.walk)) {
    if (ball_usable(world)) skills::add_track_ball(world.ball.relative_m, sensors, ctx_, &out.walk);
    out.walk = ctx_.limit(out.walk);
    out.skill = Skill::kForwardBackup;
    out.intention = Intention::kSupporting;
    return out;
  }

  const bool have_ball = ball_usable(world);
  // 3. A teammate takes the ball: support it.
  if (have_ball && !call.mine && world.ball.relative_m.norm() >= ctx_.params.backoff_ignore_ball_m) {
    reset_find();
    const double side = world.pose_team.y_m >= world.ball_team_m.y ? 1.0 : -1.0;
    Vec2 point{world.ball_team_m.x - kSupportBackM, world.ball_team_m.y + side * kSupportSideM};
    point.x = std::clamp(point.x, -field_.half_length_m() + 0.3, field_.half_length_m() - 0.3);
    point.y = std::clamp(point.y, -field_.half_width_m() + 0.2, field_.half_width_m() - 0.2);
    const Vec2 point_body = team_to_body(world, point);
    out.walk = walk_to(point_body.norm() > 0.05 ? point_body : Vec2{}, world.ball.relative_m, ctx_);
    skills::add_track_ball(world.ball.relative_m, sensors, ctx_, &out.walk);
    out.walk = ctx_.limit(out.walk);
    out.skill = Skill::kForwardSupport;
    out.intention = Intention::kSupporting;
    return out;
  }

  // 4. No ball: findBall.
  if (!have_ball) return find_ball(world, in);
  reset_find();

  // 5. kickBall.
  if (skills::can_kick(world, aim, ctx_)) {
    kick_.start();
    out.walk = kick_.step(world, sensors, aim, ctx_);
    if (kick_.phase() != skills::KickPhase::kAborted) {
      out.skill = Skill::kForwardKick;
      out.skill_step = skills::kick_phase_name(kick_.phase());
      return out;
    }
  }

  // 6-7. chargeBall or getBehindBall.
  return charge_or_behind(world, in);
}

}  // namespace legged::robot::roles
