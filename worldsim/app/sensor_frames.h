// The per-robot camera part of each tick's SensorFrames, in either camera
// mode (DESIGN section 4; docs/vision.md):
//   - blobs: worldsim/camera/blob_camera.h's synthesised blobs (fast mode);
//   - image: worldsim/camera/image_camera.h's YUV image at the robot
//     model's camera resolution; the robot classifies it and forms blobs.
//
// REQUIRES: the World (field, robot model, match seed), a camera mode and,
//           for image mode, an ImageCameraDef (lighting, noise, blur); per
//           call the tick's Scene and the robot's wire id.
// PROVIDES: SensorFrameRenderer::fill(): the complete SensorFrame of one
//           robot (msg_convert.h's fill_sensor_frame plus the image).
//           Image noise is seeded by (match seed, robot, tick), so the same
//           match gives the same bytes. Motion blur follows the camera's
//           angular speed: the body's turn rate plus the head pan's rate
//           since the robot's previous frame (the renderer keeps the pans;
//           this is its only state that advances with a rendered frame).
//           advance_without_rendering() advances it as fill() would, for a
//           world rebuilt from its journal (worldsim/journal/world_journal.h).
//
// Not thread-safe (it keeps the previous head pans): one per world loop.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "common/core/robot_id.h"
#include "sensor.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/camera_mode.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/physics/world.h"

namespace legged::worldsim {

class SensorFrameRenderer {
 public:
  // `world` must outlive the renderer (its field and robot model are used).
  SensorFrameRenderer(const World& world, CameraMode mode, const ImageCameraDef& image_def = ImageCameraDef());

  CameraMode mode() const { return mode_; }

  // Fills the SensorFrame robot `wire_id` gets for the world's current tick.
  void fill(const Scene& scene, int wire_id, uint32_t game_revision, legged::msg::SensorFrame* out);

  // Leaves the renderer as if fill() had rendered the frames of robots
  // 0..robots-1 for the world's current tick, without rendering them.
  void advance_without_rendering(int robots);

 private:
  const World& world_;
  CameraMode mode_;
  BlobCamera blob_camera_;
  std::unique_ptr<ImageCamera> image_camera_;  // image mode only
  std::array<std::optional<double>, kMaxRobots> last_pan_rad_{};
};

}  // namespace legged::worldsim
