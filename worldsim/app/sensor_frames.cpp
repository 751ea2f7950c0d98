#include "worldsim/app/sensor_frames.h"

#include <cmath>

#include "common/core/timing.h"
#include "worldsim/app/msg_convert.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::worldsim {

namespace {


ImageCameraDef at_model_resolution(ImageCameraDef def, const RobotModel& model) {
  def.width_px = model.camera.width_px;
  def.height_px = model.camera.height_px;
  return def;
}

}  // namespace

SensorFrameRenderer::SensorFrameRenderer(const World& world, CameraMode mode, const ImageCameraDef& image_def)
    : world_(world), mode_(mode), blob_camera_(world.def().field, world.def().robot) {
  if (mode_ == CameraMode::kImage) {
    image_camera_ = std::make_unique<ImageCamera>(world.def().field, world.def().robot,
                                                  at_model_resolution(image_def, world.def().robot));
  }
}

void SensorFrameRenderer::advance_without_rendering(int robots) {
  if (mode_ != CameraMode::kImage) return;
  for (int id = 0; id < robots && id < kMaxRobots; ++id) last_pan_rad_[id] = read_sensors(world_, id).head_pan_rad;
}

void SensorFrameRenderer::fill(const Scene& scene, int wire_id, uint32_t game_revision,
                               legged::msg::SensorFrame* out) {
  const SensorReadings sensors = read_sensors(world_, wire_id);
  if (mode_ == CameraMode::kBlobs) {
    fill_sensor_frame(world_, wire_id, game_revision, blob_camera_.render_blobs(scene, wire_id), sensors, out);
    return;
  }
  fill_sensor_frame(world_, wire_id, game_revision, BlobList{}, sensors, out);
  std::optional<double>& last_pan = last_pan_rad_[wire_id];
  const double pan_rate_radps = last_pan ? (sensors.head_pan_rad - *last_pan) / kTickS : 0.0;
  last_pan = sensors.head_pan_rad;
  const double angular_speed_radps = world_.robot(wire_id).omega_radps + pan_rate_radps;
  const YuvFrame frame = image_camera_->render(scene, wire_id, world_.def().seed, world_.tick(), angular_speed_radps);
  set_camera_image(frame.width, frame.height, frame.yuv, out);
}

}  // namespace legged::worldsim
