// The robot distance curve as data: configs/vision/robot_distance.yaml,
// written by tools/robot_distance_fit and committed, read by whatever
// builds a robot brain (the robot process, the in-process engine, the eval
// tools) at start-up.
//
// It lives in configs/ with the other committed data the robot reads at run
// time (robot.yaml, the walk profiles that legged walk-optimise writes), so
// it is found the same way: config_dir() (LEGGED_CONFIG_DIR, --config-dir
// or the source tree's configs/). It does not go beside the default colour
// table (<build>/colour/default.lct): that table is a build product, remade
// by every build and never committed, while the curve is fitted by a tool
// run by hand and kept in the repository, so the robot core builds
// without rendering anything.
//
// File format (YAML, every key required, no others):
//   a_m:  A in metres,  [1e-9, 100]
//   b_px: B in pixels,  [1, 1e12]
//   c:    C (no unit),  [0.01, 10]
// of visualDist = A [ln(B / avgPixels)]^C (robot_distance.h). Numbers are
// written with 17 significant digits, so a file read back gives the exact
// doubles that were written. Comment lines (#) say how the file was made.
//
// PROVIDES:
//   - robot_distance_path(config_dir): <config_dir>/vision/robot_distance.yaml;
//   - load_robot_distance(path): the curve, or a Status "<file>: <what>"
//     (no such file, with how to make one; YAML syntax, "<file>:<line>:
//     <key>: <what>" for a missing, unknown, non-numeric or out-of-range
//     key);
//   - parse_robot_distance(text, name): the same from text, `name` standing
//     for the file in errors;
//   - robot_distance_yaml(fit, comment): the file text for fit, `comment`
//     (lines; may be empty) as its leading # lines. What load reads back.
// Pure but for load_robot_distance reading its file.
#pragma once

#include <string>

#include "common/core/status.h"
#include "robot/perception/robots/robot_distance.h"

namespace legged::robot {

std::string robot_distance_path(const std::string& config_dir);

Expected<RobotDistanceFit> load_robot_distance(const std::string& path);

Expected<RobotDistanceFit> parse_robot_distance(const std::string& text, const std::string& name);

std::string robot_distance_yaml(const RobotDistanceFit& fit, const std::string& comment);

}  // namespace legged::robot
