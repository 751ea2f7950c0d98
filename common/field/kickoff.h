// Kick-off placement (the referee placed the robots by hand in 2000; here
// the referee places them through WorldControl, and a robot assumes it
// stands there when the game enters SET).
//
// Each team stands in its own half. Player 1 (the goalie) in front of its
// own goal; players 2 and 3 further out. The kicking-off team's player 2
// stands just behind the ball at the centre spot, facing the target goal.
#pragma once

#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/field/field_model.h"

namespace legged {

Pose2D kickoff_pose(const FieldModel& field, RobotId id, bool attacks_yellow, bool kicking_off);

}  // namespace legged
