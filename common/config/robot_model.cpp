#include "common/config/robot_model.h"

#include "common/config/config_reader.h"
#include "common/core/geometry.h"

namespace legged {

namespace {

// Reads an angle given in degrees in the file into radians.
void optional_deg(ConfigMap& m, const std::string& key, double* out_rad, Range range_deg) {
  double deg = rad_to_deg(*out_rad);
  m.optional(key, &deg, range_deg);
  *out_rad = deg_to_rad(deg);
}

}  // namespace

void read_odometry_calibration(ConfigMap& m, OdometryCalibration* c) {
  m.optional("forward_gain", &c->forward_gain, Range{0.1, 3.0})
      .optional("forward_offset_cm", &c->forward_offset_cm, Range{-5.0, 5.0})
      .optional("left_gain", &c->left_gain, Range{0.1, 3.0})
      .optional("left_offset_cm", &c->left_offset_cm, Range{-5.0, 5.0})
      .optional("turn_gain", &c->turn_gain, Range{0.1, 3.0})
      .optional("turn_offset_deg", &c->turn_offset_deg, Range{-20.0, 20.0});
}

Expected<RobotModel> RobotModel::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  RobotModel r;
  ConfigMap root = file->root();

  ConfigMap cam = root.child("camera");
  cam.optional("width_px", &r.camera.width_px, Range{8, 640})
      .optional("height_px", &r.camera.height_px, Range{6, 480});
  optional_deg(cam, "hfov_deg", &r.camera.hfov_rad, Range{10, 170});
  optional_deg(cam, "vfov_deg", &r.camera.vfov_rad, Range{10, 170});

  ConfigMap head = root.child("head");
  optional_deg(head, "tilt_min_deg", &r.head.tilt_min_rad, Range{-180, 180});
  optional_deg(head, "tilt_max_deg", &r.head.tilt_max_rad, Range{-180, 180});
  optional_deg(head, "pan_min_deg", &r.head.pan_min_rad, Range{-180, 180});
  optional_deg(head, "pan_max_deg", &r.head.pan_max_rad, Range{-180, 180});
  head.optional("neck_height_m", &r.head.neck_height_m, Range{0.02, 1.0})
      .optional("neck_forward_m", &r.head.neck_forward_m, Range{0.0, 0.5})
      .optional("snout_length_m", &r.head.snout_length_m, Range{0.0, 0.3});
  optional_deg(head, "max_speed_degps", &r.head.max_speed_radps, Range{1, 3600});
  if (r.head.tilt_min_rad >= r.head.tilt_max_rad) head.fail("tilt_min_deg", "must be below tilt_max_deg");
  if (r.head.pan_min_rad >= r.head.pan_max_rad) head.fail("pan_min_deg", "must be below pan_max_deg");

  ConfigMap body = root.child("body");
  body.optional("length_m", &r.body.length_m, Range{0.05, 1.0})
      .optional("width_m", &r.body.width_m, Range{0.03, 1.0})
      .optional("mass_kg", &r.body.mass_kg, Range{0.1, 50})
      .optional("uniform_height_m", &r.body.uniform_height_m, Range{0.0, 1.0})
      .optional("uniform_size_m", &r.body.uniform_size_m, Range{0.01, 1.0});

  ConfigMap walk = root.child("walk_limits");
  walk.optional("max_forward_mps", &r.walk.max_forward_mps, Range{0.01, 2.0})
      .optional("max_left_mps", &r.walk.max_left_mps, Range{0.0, 2.0});
  optional_deg(walk, "max_turn_degps", &r.walk.max_turn_radps, Range{1, 1440});

  ConfigMap ir = root.child("ir");
  ir.optional("min_range_m", &r.ir.min_range_m, Range{0.0, 5.0})
      .optional("max_range_m", &r.ir.max_range_m, Range{0.05, 5.0})
      .optional("no_target_m", &r.ir.no_target_m, Range{0.05, 10.0});
  optional_deg(ir, "pitch_cutoff_deg", &r.ir.pitch_cutoff_rad, Range{-90, 0});

  ConfigMap odo = root.child("odometry_calibration");
  ConfigMap fast = odo.child("fast_trot");
  read_odometry_calibration(fast, &r.odometry_calibration[0]);
  ConfigMap trot = odo.child("trot");
  read_odometry_calibration(trot, &r.odometry_calibration[1]);

  Status s = root.finish();
  if (!s.ok()) return s;
  return r;
}

}  // namespace legged
