#include "robot/behaviour/roles/penalty_fence.h"

#include <algorithm>
#include <cmath>

#include "robot/behaviour/team/ball_call.h"

namespace legged::robot::roles {

bool teammate_holds_own_penalty_region(RobotId self, const BehaviourInputs& in, const FieldModel& field,
                                       bool attacks_yellow) {
  const GoalColour own_goal = attacks_yellow ? GoalColour::kBlue : GoalColour::kYellow;
  const TeamGameState& team = in.game.team(self.team);
  for (const teamcomm::TeamReport& r : in.teammates) {
    if (!team::fresh_teammate_report(r, self, in.tick)) continue;
    if (r.sender.player < 1 || r.sender.player > kPlayersPerTeam) continue;  // indexes penalized[] below
    if (team.penalized[static_cast<size_t>(r.sender.player - 1)]) continue;
    if (r.role == teamcomm::Role::kGoalie || field.in_penalty_region(r.pose.position(), own_goal)) return true;
  }
  return false;
}

bool FenceBox::contains(const Vec2& team_m) const { return team_m.x < max_x_m && std::abs(team_m.y) < half_y_m; }

FenceBox own_penalty_fence_box(const FieldModel& field, double margin_m) {
  FenceBox box;
  box.max_x_m = -field.half_length_m() + field.def().penalty_depth_m + margin_m;
  box.half_y_m = field.def().penalty_width_m / 2.0 + margin_m;
  return box;
}

WalkCommand fence_walk(const Pose2D& pose_team, const FenceBox& box, WalkCommand cmd,
                       const skills::SkillContext& ctx) {
  const Vec2 p = pose_team.position();
  if (box.contains(p)) {
    // Out through the nearer open side (upfield or sideways), full speed.
    const double to_front = box.max_x_m - p.x;
    const double to_side = box.half_y_m - std::abs(p.y);
    const Vec2 out_team = to_front <= to_side ? Vec2{1.0, 0.0} : Vec2{0.0, p.y >= 0.0 ? 1.0 : -1.0};
    const Vec2 out_body = out_team.rotated(-pose_team.heading_rad) * ctx.walk.max_forward_m_per_step;
    cmd.forward_m_per_step = out_body.x;
    cmd.left_m_per_step = out_body.y;
    return ctx.limit(cmd);
  }
  // Outside: the nearest point of the box and the outward normal there.
  const Vec2 nearest{std::min(p.x, box.max_x_m), std::clamp(p.y, -box.half_y_m, box.half_y_m)};
  const Vec2 gap = p - nearest;
  const double gap_m = gap.norm();
  if (gap_m < 1e-9) return cmd;
  const Vec2 normal = gap * (1.0 / gap_m);
  const Vec2 step_team = Vec2{cmd.forward_m_per_step, cmd.left_m_per_step}.rotated(pose_team.heading_rad);
  const double along = step_team.dot(normal);  // < 0: toward the box
  if (along >= -gap_m) return cmd;
  const Vec2 cut_team = step_team + normal * (-gap_m - along);
  const Vec2 cut_body = cut_team.rotated(-pose_team.heading_rad);
  cmd.forward_m_per_step = cut_body.x;
  cmd.left_m_per_step = cut_body.y;
  return cmd;
}

}  // namespace legged::robot::roles
