// For tests: the robot distance curve the robot runs with, read from the
// committed configs/vision/robot_distance.yaml of the source tree
// (robot_distance_file.h). A test binary that cannot read it stops at once
// with the loader's error on stderr (exit code 1). Read once per binary.
#pragma once

#include <cstdio>
#include <cstdlib>

#include "common/config/config_paths.h"
#include "robot/perception/robots/robot_distance_file.h"

namespace legged::robot::testing {

inline const RobotDistanceFit& committed_robot_distance() {
  static const RobotDistanceFit curve = [] {
    auto fit = load_robot_distance(robot_distance_path(config_dir()));
    if (!fit) {
      std::fprintf(stderr, "error: %s\n", fit.status().message().c_str());
      std::exit(1);
    }
    return *fit;
  }();
  return curve;
}

}  // namespace legged::robot::testing
