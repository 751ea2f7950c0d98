#include "tools/robot_distance_fit/curve_file.h"

#include <cstdio>
#include <vector>

#include "robot/perception/robots/robot_distance_file.h"

namespace legged::tools {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Expected<FittedCurve> fit_robot_distance(const FieldModel& field, const RobotModel& model,
                                         std::shared_ptr<const robot::vision::ColourTable> table,
                                         const RobotSampleParams& params) {
  const std::vector<RobotSample> rendered = render_robot_samples(field, model, std::move(table), params);
  std::vector<DistanceSample> samples;
  for (const RobotSample& s : rendered) {
    if (s.whole_in_view) samples.push_back({s.patches.avg_pixels, s.true_distance_m});
  }
  auto fit = fit_distance_curve(samples);
  if (!fit) return fit.status();
  return FittedCurve{*fit, static_cast<int>(rendered.size())};
}

std::string fit_command_line(const FitCommand& c) {
  const RobotSampleParams d;
  const RobotSampleParams& p = c.params;
  std::string line = "build/bin/robot_distance_fit";
  if (!c.colour_table.empty()) line += " --colour-table " + c.colour_table;
  if (p.count != d.count) line += " --samples " + std::to_string(p.count);
  if (p.seed != d.seed) line += " --seed " + std::to_string(p.seed);
  if (p.min_centre_m != d.min_centre_m) line += " --min-distance " + number(p.min_centre_m);
  if (p.max_centre_m != d.max_centre_m) line += " --max-distance " + number(p.max_centre_m);
  if (p.noise_sigma != d.noise_sigma) line += " --noise " + number(p.noise_sigma);
  if (!c.config_dir.empty()) line += " --config-dir " + c.config_dir;
  return line + " --out " + c.out;
}

std::string curve_file_text(const FittedCurve& fit, const FitCommand& command) {
  const RobotSampleParams& p = command.params;
  const CurveFitResult& r = fit.result;
  char stats[400];
  std::snprintf(stats, sizeof stats,
                "Least-squares fitted to %d whole-in-view samples of %d rendered (seed %llu,\n"
                "%s..%s m to the robot's centre, noise %s): relative error RMS %.4f, median %.4f.\n",
                r.samples, fit.rendered, static_cast<unsigned long long>(p.seed), number(p.min_centre_m).c_str(),
                number(p.max_centre_m).c_str(), number(p.noise_sigma).c_str(), r.rms_relative_error,
                r.median_relative_error);
  const std::string table =
      command.colour_table.empty() ? "the build's default colour table" : "colour table " + command.colour_table;
  const std::string comment =
      "The robot distance curve visualDist = A [ln(B / avgPixels)]^C the robot recognises\n"
      "robots with (robot/perception/robots/robot_distance.h; this file's format:\n"
      "robot_distance_file.h): a_m = A in metres, b_px = B in pixels, c = C.\n"
      "Made by tools/robot_distance_fit with " + table + "; do not edit.\n"
      "To remake it, run in the source root after a build:\n"
      "  " + fit_command_line(command) + "\n" + stats;
  return robot::robot_distance_yaml(r.fit, comment);
}

}  // namespace legged::tools
