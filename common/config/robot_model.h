// The robot's body, head and camera (configs/robot.yaml, DESIGN section 8).
// Shared by the world (to simulate the body and synthesise the camera) and
// the robot (to interpret its camera). Units SI; angles in radians in the
// struct, degrees in the file where the key says so.
#pragma once

#include <array>

#include <string>

#include "common/core/status.h"

namespace legged {

struct CameraDef {
  int width_px = 88;
  int height_px = 60;
  double hfov_rad = 1.00531;   // 57.6 degrees
  double vfov_rad = 0.83427;   // 47.8 degrees
};

struct HeadDef {
  double tilt_min_rad = -1.39626;  // -80 degrees
  double tilt_max_rad = 0.05236;   // +3 degrees
  double pan_min_rad = -1.62316;   // -93 degrees
  double pan_max_rad = 1.62316;    // +93 degrees
  double neck_height_m = 0.12;     // neck (tilt) joint above the ground, standing
  double neck_forward_m = 0.10;    // neck joint ahead of the body centre
  double snout_length_m = 0.06;    // neck joint to camera, along the head
  double max_speed_radps = 6.0;    // head servo speed limit
};

struct BodyDef {
  double length_m = 0.24;
  double width_m = 0.12;
  double mass_kg = 1.6;
  double uniform_height_m = 0.06;  // height of the uniform patches' bottom edge
  double uniform_size_m = 0.08;    // height of the uniform patches
};

struct WalkLimitsDef {
  // The direct walk (`worldsim --legs off`): body speeds are capped here;
  // with legs on the body goes where its paws put it.
  double max_forward_mps = 0.20;
  double max_left_mps = 0.12;
  double max_turn_radps = 2.0;
};

struct IrDef {
  double min_range_m = 0.10;
  double max_range_m = 0.80;
  double no_target_m = 1.501;      // the seed's "full range" reading
  double pitch_cutoff_rad = -0.2618;  // pointing down more than 15 degrees reads full range
};

// PWalk's odometry calibration (robot/motion/pwalk/pwalk.h, seed 6.5:
// "scaled using calibration equations"): the step a walk actually achieves
// from the one commanded, per axis: achieved = gain x commanded + offset
// (offsets apply to every walking step, stepping on the spot included).
// Identity unless configs/robot.yaml odometry_calibration (fitted by
// `legged walk-eval --fit-calibration`) or a walk profile says otherwise.
struct OdometryCalibration {
  double forward_gain = 1.0;
  double forward_offset_cm = 0.0;
  double left_gain = 1.0;
  double left_offset_cm = 0.0;
  double turn_gain = 1.0;
  double turn_offset_deg = 0.0;
};
constexpr int kCalibratedWalkTypes = 2;  // the gaits, by gait_index (common/core/walk_type.h)

// Reads the calibration keys (forward_gain, forward_offset_cm, left_gain,
// left_offset_cm, turn_gain, turn_offset_deg; all optional) of one map
// into c: robot.yaml's and a walk profile's odometry sections.
class ConfigMap;
void read_odometry_calibration(ConfigMap& m, OdometryCalibration* c);

struct RobotModel {
  CameraDef camera;
  HeadDef head;
  BodyDef body;
  WalkLimitsDef walk;
  IrDef ir;
  // Keys odometry_calibration.fast_trot and .trot; indexed by walk type.
  std::array<OdometryCalibration, kCalibratedWalkTypes> odometry_calibration{};

  static Expected<RobotModel> load(const std::string& path);
};

}  // namespace legged
