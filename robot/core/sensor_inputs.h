// What the robot's own sensors give the brain for one tick (DESIGN
// section 6, SensorFrame), with the GameState the frame names and the
// teammates' reports teamcomm delivered: the input of RobotBrain::step(),
// of which each stage reads its part. Never truth.
//
// Units: radians, metres; joint order and image layout as commented.
// Plain values, copied freely.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "common/core/blob.h"
#include "common/core/game_state.h"
#include "teamcomm/team_report.h"

namespace legged::robot {

// Joint values (radians), leg order front-left, front-right, rear-left,
// rear-right; per leg rotator, shoulder, knee.
struct JointAngles {
  std::array<double, 12> leg_rad{};
  double head_tilt_rad = 0.0;
  double head_pan_rad = 0.0;
  double head_roll_rad = 0.0;
  double mouth_rad = 0.0;
};

// The camera's YUV image in image camera mode (empty in blob mode):
// width x height pixels, Y U V bytes each, row-major (robot/vision/image.h).
struct CameraImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> yuv;
  bool empty() const { return yuv.empty(); }
};

// The part of a tick's inputs that is not the camera: the game, the body's
// own sensors and the teammates' reports. What the behaviour stage gets
// (robot/behaviour/behaviour.h): it never sees the image or the blobs,
// only what perception and the world model made of them.
struct BehaviourInputs {
  int64_t tick = 0;
  GameState game;
  JointAngles joints;           // servo readings
  double ir_range_m = 1.501;
  bool chin_switch = false;
  double mouth_load = 0.0;
  // The newest report of each teammate that teamcomm delivered for this
  // tick (own team only, well formed); empty with --teamcomm off.
  std::vector<teamcomm::TeamReport> teammates;
};

// Everything the brain gets for a tick: the above and the camera.
struct RobotInputs : BehaviourInputs {
  BlobList blobs;               // the camera's blobs this tick (blob mode); ignored when image is set
  CameraImage image;            // image mode: the brain classifies it and forms the blobs
};

}  // namespace legged::robot
