#include "robot/perception/robots/robot_distance_file.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/config/config_reader.h"

namespace legged::robot {

namespace {

Expected<RobotDistanceFit> read_curve(const ConfigFile& file) {
  RobotDistanceFit fit;
  ConfigMap root = file.root();
  root.required("a_m", &fit.a_m, Range{1e-9, 100.0})
      .required("b_px", &fit.b_px, Range{1.0, 1e12})
      .required("c", &fit.c, Range{0.01, 10.0});
  if (Status s = root.finish(); !s.ok()) return s;
  return fit;
}

}  // namespace

std::string robot_distance_path(const std::string& config_dir) { return config_dir + "/vision/robot_distance.yaml"; }

Expected<RobotDistanceFit> load_robot_distance(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return Status::Error(path + ": no such robot distance curve (configs/vision/robot_distance.yaml is in the "
                                "repository; tools/robot_distance_fit makes one: docs/vision.md)");
  }
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  return read_curve(*file);
}

Expected<RobotDistanceFit> parse_robot_distance(const std::string& text, const std::string& name) {
  auto file = ConfigFile::parse(text, name);
  if (!file) return file.status();
  return read_curve(*file);
}

std::string robot_distance_yaml(const RobotDistanceFit& fit, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << (line.empty() ? "#" : "# " + line) << "\n";
  char buf[160];
  std::snprintf(buf, sizeof buf, "a_m: %.17g\nb_px: %.17g\nc: %.17g\n", fit.a_m, fit.b_px, fit.c);
  out << buf;
  return out.str();
}

}  // namespace legged::robot
