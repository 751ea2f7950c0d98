// Where ALIGN and GOBEHIND line the ball up with (team frame), and the rule
// that never lines it up from a spot the robot cannot stand on.
//
// REQUIRES: the ball's and the aim's team-frame positions as the robot
//           believes them, the field, and for reachable_line_up_point the
//           LineUpRoom of the robot (line_up_room: the field less the body,
//           and for a robot confined to a half that half).
// PROVIDES (pure):
//   line_up_point: the preferred point: the aim, except with the ball
//     within kWallBandM of a side wall (then straight up the field along
//     the wall: the robot cannot stand between ball and wall; CHINWALK
//     turns to the aim with the ball held; in a corner too) or, outside the
//     goal mouth, of the target goal line (then along that line toward the
//     mouth).
//   reachable_line_up_point: the preferred point if the robot's standing
//     point (kLineUpStandM behind the ball on the line from the point
//     through the ball) lies in its room; else the direction from the ball
//     is turned, in kLineUpScanRad steps alternately either way, to the
//     nearest one whose standing point does, and the point 1 m along it
//     returned. No direction fits: the preferred point. Against a wall or
//     the halfway line this pushes the ball diagonally into the wall (it
//     slides along it) instead of asking the robot to stand beyond it.
#pragma once

#include <cmath>

#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/behaviour/challenge/striker_tree.h"

namespace legged::robot::challenge {

constexpr double kWallBandM = 0.30;
constexpr double kLineUpStandM = 0.22;        // = kAlignDistanceM: where ALIGN holds the body centre
constexpr double kBodyClearM = 0.05;          // closer than this to a wall the body centre cannot be
constexpr double kLineUpScanRad = 0.0872665;  // 5 degrees

// Where the robot's body centre may stand (team frame, a rectangle).
struct LineUpRoom {
  double min_x_m = -1.5;
  double max_x_m = 1.5;
  double max_abs_y_m = 1.0;
  bool contains(const Vec2& p) const { return p.x >= min_x_m && p.x <= max_x_m && std::abs(p.y) <= max_abs_y_m; }
};

LineUpRoom line_up_room(const FieldModel& field, HalfConfinement half, double confinement_margin_m);

Vec2 line_up_point(const Vec2& ball_team_m, const Vec2& aim_team_m, const FieldModel& field);
Vec2 reachable_line_up_point(const Vec2& ball_team_m, const Vec2& preferred_team_m, const LineUpRoom& room);

}  // namespace legged::robot::challenge
