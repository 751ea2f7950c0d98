#include "robot/behaviour/simple_behaviour.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {
namespace {

double clamp_abs(double v, double limit) { return std::clamp(v, -limit, limit); }

}  // namespace

WalkCommand clamp_to_walk_limits(WalkCommand cmd, const TeamWalkDef& walk) {
  const double f = walk.max_forward_m_per_step, l = walk.max_left_m_per_step;
  if (f <= 0.0 || l <= 0.0) {
    cmd.forward_m_per_step = f <= 0.0 ? 0.0 : clamp_abs(cmd.forward_m_per_step, f);
    cmd.left_m_per_step = l <= 0.0 ? 0.0 : clamp_abs(cmd.left_m_per_step, l);
  } else {
    const double e = std::hypot(cmd.forward_m_per_step / f, cmd.left_m_per_step / l);
    if (e > 1.0) {
      cmd.forward_m_per_step /= e;
      cmd.left_m_per_step /= e;
    }
  }
  cmd.turn_ccw_rad_per_step = clamp_abs(cmd.turn_ccw_rad_per_step, walk.max_turn_rad_per_step);
  return cmd;
}

SimpleBehaviour::SimpleBehaviour(RobotId id, const TeamWalkDef& walk, const SimpleBehaviourDef& simple,
                                 const RobotModel& model, double ball_radius_m)
    : id_(id), walk_(walk), simple_(simple), head_(model.head), ball_radius_m_(ball_radius_m) {}

WalkCommand SimpleBehaviour::base_command() const {
  WalkCommand cmd;
  cmd.walk_type = walk_.walk_type;
  cmd.step_period_s = walk_.step_period_s();
  cmd.head_type = HeadType::kAbsolute;
  cmd.head_tilt_rad = std::clamp(0.0, head_.tilt_min_rad, head_.tilt_max_rad);
  cmd.head_pan_rad = 0.0;
  return cmd;
}

void SimpleBehaviour::track_ball(const Vec2& ball_relative_m, WalkCommand* cmd) const {
  const Vec2 from_neck = ball_relative_m - Vec2{head_.neck_forward_m, 0.0};
  const double pan = from_neck.angle_rad();
  const double tilt = std::atan2(ball_radius_m_ - head_.neck_height_m, std::max(from_neck.norm(), 0.05));
  cmd->head_pan_rad = std::clamp(pan, head_.pan_min_rad, head_.pan_max_rad);
  cmd->head_tilt_rad = std::clamp(tilt, head_.tilt_min_rad, head_.tilt_max_rad);
}

BehaviourOutput SimpleBehaviour::decide(const WorldState& world, const GameState& game,
                                        int64_t tick) const {
  BehaviourOutput out;
  out.walk = base_command();
  const TeamGameState& team = game.team(id_.team);
  const bool penalized = id_.player >= 1 && id_.player <= kPlayersPerTeam && team.penalized[id_.player - 1];
  if (game.state != PlayState::kPlaying || game.paused || penalized) {
    out.skill = Skill::kStand;
    return out;
  }

  WalkCommand& cmd = out.walk;
  const BallBelief& ball = world.ball;
  if (!ball.known || ball.age_s >= simple_.ball_memory_s) {
    out.skill = Skill::kSearch;
    const double side = ball.known && ball.last_sighting.bearing_rad < 0.0 ? -1.0 : 1.0;
    cmd.turn_ccw_rad_per_step = side * simple_.search_turn_fraction * walk_.max_turn_rad_per_step;
    const int64_t phase_ticks = ((tick % kSearchSweepTicks) + kSearchSweepTicks) % kSearchSweepTicks;
    const double phase = static_cast<double>(phase_ticks) / kSearchSweepTicks;
    const double sweep = 1.0 - 4.0 * std::abs(phase - 0.5);  // triangle in [-1, 1]
    cmd.head_pan_rad = std::clamp(0.8 * sweep * head_.pan_max_rad, head_.pan_min_rad, head_.pan_max_rad);
    cmd.head_tilt_rad = std::clamp(kSearchHeadTiltRad, head_.tilt_min_rad, head_.tilt_max_rad);
    out.walk = clamp_to_walk_limits(cmd, walk_);
    return out;
  }

  const Vec2 ball_rel = ball.relative_m;
  const double ball_bearing = ball_rel.angle_rad();
  const double goal_bearing = world.target_goal.bearing_rad();
  track_ball(ball_rel, &cmd);
  cmd.turn_ccw_rad_per_step = ball_bearing;

  if (std::abs(normalize_angle_rad(goal_bearing - ball_bearing)) < simple_.aligned_rad) {
    out.skill = Skill::kPush;
    cmd.forward_m_per_step = walk_.max_forward_m_per_step * std::clamp(std::cos(ball_bearing), 0.0, 1.0);
    out.walk = clamp_to_walk_limits(cmd, walk_);
    return out;
  }

  out.skill = Skill::kApproach;
  Vec2 goal_dir = world.target_goal.relative_m - ball_rel;
  goal_dir = goal_dir.norm() > 1e-6 ? goal_dir * (1.0 / goal_dir.norm()) : Vec2{1.0, 0.0};
  const Vec2 behind = ball_rel - goal_dir * simple_.behind_ball_m;
  Vec2 target = behind;
  // Do not walk through the ball (it would go the wrong way): pass it on the
  // side of the goal-ball line the robot is on.
  const double clearance_m = 0.75 * simple_.behind_ball_m + ball_radius_m_;
  if (distance_point_segment(ball_rel, Vec2{}, behind) < clearance_m) {
    const Vec2 normal{-goal_dir.y, goal_dir.x};
    const double side = normal.dot(ball_rel * -1.0) < 0.0 ? -1.0 : 1.0;
    target = ball_rel + normal * (side * clearance_m);
  }
  cmd.forward_m_per_step = target.x;
  cmd.left_m_per_step = target.y;
  out.walk = clamp_to_walk_limits(cmd, walk_);
  return out;
}

}  // namespace legged::robot
