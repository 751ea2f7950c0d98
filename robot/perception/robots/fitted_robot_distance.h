// The robot distance curve's constants the build fitted (RobotDistanceFit,
// robot_distance.h): tools/robot_distance_fit renders robots at known
// distances with the image camera, classifies them with the default colour
// table, measures group_uniform_patches' avg_pixels and fits A, B, C by
// least squares (docs/vision.md, "Robots"). The numbers live only in the
// header the build generates (robot_distance_fit.generated.h in the build
// tree); nothing here is written by hand.
#pragma once

#include "robot/perception/robots/robot_distance.h"

namespace legged::robot {

RobotDistanceFit fitted_robot_distance();

}  // namespace legged::robot
