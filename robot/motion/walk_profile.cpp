#include "robot/motion/walk_profile.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/config/config_reader.h"

namespace legged {

Expected<WalkProfile> WalkProfile::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  WalkProfile p;
  p.name = std::filesystem::path(path).stem().string();
  ConfigMap root = file->root();
  // The ranges of pwalk::validate() (robot/motion/pwalk/para_walk_params.h).
  int gait = 0;
  root.required("walk_type", &gait, Range{0, 1})
      .required("pg", &p.pg, Range{5, 500})
      .required("hf_mm", &p.hf_mm, Range{30, 130})
      .required("hb_mm", &p.hb_mm, Range{30, 140})
      .required("hdf_mm", &p.hdf_mm, Range{0.001, 50})
      .required("hdb_mm", &p.hdb_mm, Range{0.001, 50})
      .required("ffo_mm", &p.ffo_mm, Range{-80, 80})
      .required("fso_mm", &p.fso_mm, Range{-30, 80})
      .required("bfo_mm", &p.bfo_mm, Range{-80, 80})
      .required("bso_mm", &p.bso_mm, Range{-30, 80});
  p.walk_type = gait == 0 ? WalkType::kFastTrot : WalkType::kTrot;
  if (p.pg % 5 != 0) root.fail("pg", "must be a positive multiple of 5");
  if (root.has("max_forward_m_per_step")) {
    double v = 0.0;
    root.required("max_forward_m_per_step", &v, Range{0.0, 0.3});
    p.max_forward_m_per_step = v;
  }
  if (root.has("odometry")) {
    OdometryCalibration c;
    ConfigMap odo = root.child("odometry");
    read_odometry_calibration(odo, &c);
    p.odometry = c;
  }
  Status s = root.finish();
  if (!s.ok()) return s;
  return p;
}

std::string walk_profile_yaml(const WalkProfile& p, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  char buf[128];
  auto num = [&](const char* key, double v) {
    std::snprintf(buf, sizeof buf, "%s: %.3f\n", key, v);
    out << buf;
  };
  out << "walk_type: " << static_cast<int>(walk_type_octet(p.walk_type)) << "\n";
  out << "pg: " << p.pg << "\n";
  num("hf_mm", p.hf_mm);
  num("hb_mm", p.hb_mm);
  num("hdf_mm", p.hdf_mm);
  num("hdb_mm", p.hdb_mm);
  num("ffo_mm", p.ffo_mm);
  num("fso_mm", p.fso_mm);
  num("bfo_mm", p.bfo_mm);
  num("bso_mm", p.bso_mm);
  if (p.max_forward_m_per_step) {
    std::snprintf(buf, sizeof buf, "max_forward_m_per_step: %.4f\n", *p.max_forward_m_per_step);
    out << buf;
  }
  if (p.odometry) {
    const OdometryCalibration& c = *p.odometry;
    out << "odometry:\n";
    std::snprintf(buf, sizeof buf, "  forward_gain: %.4f\n  forward_offset_cm: %.4f\n", c.forward_gain,
                  c.forward_offset_cm);
    out << buf;
    std::snprintf(buf, sizeof buf, "  left_gain: %.4f\n  left_offset_cm: %.4f\n", c.left_gain, c.left_offset_cm);
    out << buf;
    std::snprintf(buf, sizeof buf, "  turn_gain: %.4f\n  turn_offset_deg: %.4f\n", c.turn_gain, c.turn_offset_deg);
    out << buf;
  }
  return out.str();
}

}  // namespace legged
