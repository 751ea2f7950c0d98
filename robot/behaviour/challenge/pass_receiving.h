// Where the collaboration's shooter waits for the pass (ours; seed 9.2.3
// only says the shooter "executes the same strategy as the striker").
//
// The passer walks the ball toward the beacon beside the target goal on
// its side and shoots at it (challenge_params.h, AimKind::kGoalBeacon), so
// the pass runs along the line from the ball to that beacon. A shooter
// waiting on that line stops the ball with its body in the open field,
// instead of letting it roll on into the corner by the beacon, where the
// wall leaves no room to line it up.
//
// REQUIRES: the ball's team-frame position as the shooter believes it, the
//           field, and the team-frame x at which to wait (in the front half).
// PROVIDES: pass_line_beacon_team_m(): the beacon the pass is expected to go
//           to (the one beside the target goal on the ball's side; y = 0
//           picks +y); receiving_point_team_m(): the point of the line from
//           the ball to it at receive_x_m, its y kept kReceiveWallClearM
//           inside the side walls. Pure.
#pragma once

#include "common/core/geometry.h"
#include "common/field/field_model.h"

namespace legged::robot::challenge {

constexpr double kReceiveWallClearM = 0.25;  // body half-length and a step of room to the wall

Vec2 pass_line_beacon_team_m(const Vec2& ball_team_m, const FieldModel& field);
Vec2 receiving_point_team_m(const Vec2& ball_team_m, const FieldModel& field, double receive_x_m);

}  // namespace legged::robot::challenge
