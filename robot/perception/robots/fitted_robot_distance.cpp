#include "robot/perception/robots/fitted_robot_distance.h"

// Generated at build time by tools/robot_distance_fit (tools/CMakeLists.txt).
#include "robot_distance_fit.generated.h"

namespace legged::robot {

RobotDistanceFit fitted_robot_distance() {
  return {generated::kRobotDistanceA_m, generated::kRobotDistanceB_px, generated::kRobotDistanceC};
}

}  // namespace legged::robot
