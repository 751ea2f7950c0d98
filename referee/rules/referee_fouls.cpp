// RefereeCore's fouls and stoppages: stuck ball, illegal defender, locked
// robots and the penalties they lead to (contract in referee_core.h).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "referee/rules/referee_core.h"

namespace legged::referee {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Separated robots are kept this far inside the field's walls.
constexpr double kWallMarginM = 0.15;

double distance(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

std::string seconds_text(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

}  // namespace

std::vector<Vec2> neutral_spots(const FieldModel& field) {
  const double qx = field.half_length_m() / 2, qy = field.half_width_m() / 2;
  return {{0.0, 0.0}, {qx, qy}, {qx, -qy}, {-qx, qy}, {-qx, -qy}};
}

Vec2 nearest_neutral_spot(const FieldModel& field, const Vec2& p) {
  const std::vector<Vec2> spots = neutral_spots(field);
  Vec2 best = spots.front();
  for (const Vec2& s : spots) {
    if (distance(s, p) < distance(best, p)) best = s;
  }
  return best;
}

Pose2D return_pose(const FieldModel& field, RobotId id, bool attacks_yellow) {
  const double own_side = attacks_yellow ? -1.0 : 1.0;
  // Player 1 nearest the halfway line, the others further into the own half.
  const double x = own_side * (0.15 + 0.3 * (id.player - 1));
  return {x, field.half_width_m() - 0.2, -kPi / 2};
}

bool RefereeCore::penalized(int wire) const {
  const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  return state_.team(id.team).penalized[id.player - 1];
}

void RefereeCore::reset_fouls() {
  fouls_primed_ = false;
  ball_still_ticks_ = 0;
  region_entry_tick_.fill(-1);
  locks_.fill(LockTrack{});
}

void RefereeCore::run_fouls(const TruthView& truth, RefereeStep* out) {
  check_stuck_ball(truth, out);
  check_defenders(truth, out);
  check_locked(truth, out);
  fouls_primed_ = true;
}

void RefereeCore::check_stuck_ball(const TruthView& truth, RefereeStep* out) {
  if (stuck_ball_ticks_ == 0) return;
  if (!fouls_primed_ || distance(truth.ball_m, ball_anchor_m_) > rules_.stuck_ball_progress_m) {
    ball_anchor_m_ = truth.ball_m;
    ball_still_ticks_ = 0;
    return;
  }
  if (++ball_still_ticks_ >= stuck_ball_ticks_) {
    drop_ball(truth.ball_m, "no progress for " + seconds_text(rules_.stuck_ball_s), out);
  }
}

void RefereeCore::drop_ball(const Vec2& from, const std::string& why, RefereeStep* out) {
  const Vec2 spot = nearest_neutral_spot(field_, from);
  ControlRequest c;
  c.kind = ControlKind::kPlaceBall;
  c.pose = Pose2D{spot.x, spot.y, 0.0};
  control(out, c);
  std::ostringstream detail;
  detail << "ball dropped at (" << spot.x << ", " << spot.y << "): " << why;
  emit(out, RefereeEventType::kDropball, detail.str(), {}, std::nullopt);
  ball_anchor_m_ = spot;
  ball_still_ticks_ = 0;
}

void RefereeCore::check_defenders(const TruthView& truth, RefereeStep* out) {
  if (!rules_.illegal_defender) return;
  for (TeamColour team : {TeamColour::kRed, TeamColour::kBlue}) {
    const GoalColour defended = state_.team(team).attacks_yellow ? GoalColour::kBlue : GoalColour::kYellow;
    std::vector<int> inside;
    for (int player = 1; player <= kPlayersPerTeam; ++player) {
      const int wire = RobotId{team, player}.wire();
      const RobotTruthView& r = truth.robots[wire];
      if (penalized(wire) || !r.active || !field_.in_penalty_region(r.pose.position(), defended)) {
        region_entry_tick_[wire] = -1;
        continue;
      }
      if (region_entry_tick_[wire] < 0) region_entry_tick_[wire] = tick_;
      inside.push_back(wire);
    }
    if (inside.size() < 2) continue;
    // The first in stays (wire ids of a team rise with the player number).
    const int keeper = *std::min_element(inside.begin(), inside.end(), [&](int a, int b) {
      return region_entry_tick_[a] != region_entry_tick_[b] ? region_entry_tick_[a] < region_entry_tick_[b] : a < b;
    });
    for (int wire : inside) {
      if (wire != keeper) {
        penalize(wire, "illegal defender: " + RobotId::from_wire(keeper)->name() + " already defends the penalty region",
                 out);
      }
    }
  }
}

void RefereeCore::check_locked(const TruthView& truth, RefereeStep* out) {
  if (locked_ticks_ == 0) return;
  std::array<bool, kMaxRobots> moved{};
  const double hx = field_.half_length_m() - kWallMarginM, hy = field_.half_width_m() - kWallMarginM;
  for (int i = 0; i < kPlayersPerTeam; ++i) {
    for (int j = 0; j < kPlayersPerTeam; ++j) {
      LockTrack& lock = locks_[i * kPlayersPerTeam + j];
      const int a = RobotId{TeamColour::kRed, i + 1}.wire();
      const int b = RobotId{TeamColour::kBlue, j + 1}.wire();
      const RobotTruthView& ra = truth.robots[a];
      const RobotTruthView& rb = truth.robots[b];
      const Vec2 pa = ra.pose.position(), pb = rb.pose.position();
      if (penalized(a) || penalized(b) || !ra.active || !rb.active || moved[a] || moved[b] ||
          distance(pa, pb) >= rules_.locked_distance_m) {
        lock.ticks = 0;
        continue;
      }
      if (lock.ticks == 0 || distance(pa, lock.anchor_a) > rules_.locked_move_m ||
          distance(pb, lock.anchor_b) > rules_.locked_move_m) {
        lock = LockTrack{1, pa, pb};
        continue;
      }
      if (++lock.ticks < locked_ticks_) continue;
      lock.ticks = 0;
      const Vec2 mid = (pa + pb) * 0.5;
      Vec2 dir = pa - pb;
      // Robots on the same spot: red goes toward +x, blue toward -x.
      dir = dir.norm() > 1e-9 ? dir * (1.0 / dir.norm()) : Vec2{1.0, 0.0};
      const Vec2 na = mid + dir * rules_.separate_m, nb = mid - dir * rules_.separate_m;
      // Near a wall both shift along it, so they still end up apart.
      Vec2 shift{0.0, 0.0};
      for (const Vec2& p : {na, nb}) {
        if (p.x > hx) shift.x = std::min(shift.x, hx - p.x);
        if (p.x < -hx) shift.x = std::max(shift.x, -hx - p.x);
        if (p.y > hy) shift.y = std::min(shift.y, hy - p.y);
        if (p.y < -hy) shift.y = std::max(shift.y, -hy - p.y);
      }
      for (auto [wire, p, pose] : {std::tuple{a, na + shift, ra.pose}, std::tuple{b, nb + shift, rb.pose}}) {
        ControlRequest c;
        c.kind = ControlKind::kPlaceRobot;
        c.robot_wire_id = wire;
        c.pose = Pose2D{std::clamp(p.x, -hx, hx), std::clamp(p.y, -hy, hy), pose.heading_rad};
        control(out, c);
        moved[wire] = true;
      }
      emit(out, RefereeEventType::kRobotsSeparated,
           RobotId::from_wire(a)->name() + " and " + RobotId::from_wire(b)->name() + " locked together for " +
               seconds_text(rules_.locked_s) + ", moved apart",
           {a, b}, std::nullopt);
    }
  }
}

void RefereeCore::count_down_penalties(RefereeStep* out) {
  for (int wire = 0; wire < kMaxRobots; ++wire) {
    if (penalty_ticks_left_[wire] > 0 && --penalty_ticks_left_[wire] == 0) unpenalize(wire, "penalty served", out);
  }
}

void RefereeCore::penalize(int wire, const std::string& reason, RefereeStep* out) {
  const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  TeamGameState& team = state_.team(id.team);
  team.penalized[id.player - 1] = true;
  penalty_ticks_left_[wire] = penalty_ticks_;
  region_entry_tick_[wire] = -1;
  set_on_field(wire, false, out);
  const std::string for_how_long = penalty_ticks_ > 0 ? "for " + seconds_text(rules_.penalty_s) : "until unpenalized";
  emit(out, RefereeEventType::kPenalized, id.name() + " penalized " + for_how_long + ": " + reason, {wire}, id.team);
}

void RefereeCore::unpenalize(int wire, const std::string& why, RefereeStep* out) {
  const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  TeamGameState& team = state_.team(id.team);
  team.penalized[id.player - 1] = false;
  penalty_ticks_left_[wire] = 0;
  if (lost_[wire]) {
    // Its process is gone: it comes back when its restart answers.
    emit(out, RefereeEventType::kUnpenalized, id.name() + "'s penalty is over: " + why + "; it returns once its restart answers", {wire},
         id.team);
    return;
  }
  put_back(wire, out);
  emit(out, RefereeEventType::kUnpenalized, id.name() + " returns at the halfway line: " + why, {wire}, id.team);
}

void RefereeCore::set_on_field(int wire, bool on_field, RefereeStep* out) {
  ControlRequest c;
  c.kind = ControlKind::kSetActive;
  c.robot_wire_id = wire;
  c.active = on_field;
  control(out, c);
}

void RefereeCore::put_back(int wire, RefereeStep* out) {
  const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  set_on_field(wire, true, out);
  ControlRequest place;
  place.kind = ControlKind::kPlaceRobot;
  place.robot_wire_id = wire;
  place.pose = return_pose(field_, id, state_.team(id.team).attacks_yellow);
  control(out, place);
}

void RefereeCore::lose(int wire, const std::string& reason, RefereeStep* out) {
  const RobotId id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  lost_[wire] = true;
  lost_at_tick_[wire] = tick_;
  missed_[wire] = 0;
  state_.team(id.team).active[id.player - 1] = false;
  region_entry_tick_[wire] = -1;
  set_on_field(wire, false, out);
  emit(out, RefereeEventType::kRobotLost, id.name() + " lost: " + reason + "; off the field until its restart answers", {wire},
       id.team);
}

}  // namespace legged::referee
