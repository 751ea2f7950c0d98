// The fit end to end, as robot_distance_fit runs it and its check test
// reruns it: render the samples, fit the curve, write the data file the
// robot loads (configs/vision/robot_distance.yaml, format in
// robot/perception/robots/robot_distance_file.h).
//
// REQUIRES: the field, the robot model, a colour table, RobotSampleParams.
// PROVIDES:
//   - fit_robot_distance(): renders params.count samples
//     (render_robot_samples), fits the whole-in-view ones
//     (fit_distance_curve); the fit and how many were rendered, or the
//     fit's error. Deterministic.
//   - FitCommand / fit_command_line(): the robot_distance_fit command line
//     that makes a file (options that differ from the defaults only, in a
//     fixed order), as it is run from the source root after a build in
//     build/.
//   - curve_file_text(): the file: # lines saying what the numbers are and
//     the command that made them (to remake it: run that command), then
//     the three numbers (robot_distance_yaml).
#pragma once

#include <memory>
#include <string>

#include "common/config/robot_model.h"
#include "common/core/status.h"
#include "common/field/field_model.h"
#include "robot/vision/colour_table.h"
#include "tools/robot_distance_fit/curve_fit.h"
#include "tools/robot_distance_fit/robot_samples.h"

namespace legged::tools {

struct FittedCurve {
  CurveFitResult result;
  int rendered = 0;
};

Expected<FittedCurve> fit_robot_distance(const FieldModel& field, const RobotModel& model,
                                         std::shared_ptr<const robot::vision::ColourTable> table,
                                         const RobotSampleParams& params);

// What a run was given. Empty strings: the option was not given (the build's
// default colour table, the source tree's configs/).
struct FitCommand {
  RobotSampleParams params;
  std::string out;
  std::string colour_table;
  std::string config_dir;
};

std::string fit_command_line(const FitCommand& command);

std::string curve_file_text(const FittedCurve& fit, const FitCommand& command);

}  // namespace legged::tools
