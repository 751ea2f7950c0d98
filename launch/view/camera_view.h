// A robot's camera view for the page: what `legged view-frame` draws (the
// seed's Figure 7, robot/perception/figure/frame_figure.h) made from one
// SensorFrame as the robot received it: in image mode the image is
// classified with the colour table and blobs formed (robot/vision), in
// blob mode the frame's blobs are used (no image); the blobs are
// recognised (robot/perception/perceive.h) and the figure drawn.
//
// The message: {"kind":"camera","robot":wire id,"tick","mode":"image"|"blobs",
// "png":base64 PNG of the figure,"width_px","height_px" (the camera's),
// "blobs":[{"colour","x_min_px","y_min_px","x_max_px","y_max_px","pixels"}],
// "objects":[{"what","distance_m","bearing_rad","confidence"}]}, or
// {"kind":"camera","robot","tick","error":"..."} for a frame that cannot
// be drawn (malformed, or image mode without a colour table).
//
// Not thread-safe: one CameraView per thread (it keeps the vision's
// buffers).
#pragma once

#include <memory>
#include <string>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "robot/perception/robots/robot_distance.h"
#include "sensor.h"

namespace legged::robot::vision {
class ColourTable;
}

namespace legged::launch::view {

class CameraView {
 public:
  // `table` may be null: image frames then get an error message.
  // robot_distance: the robots' curve (the loaded one, robot_distance_file.h).
  CameraView(const FieldModel& field, const RobotModel& model, std::shared_ptr<const robot::vision::ColourTable> table,
             const robot::RobotDistanceFit& robot_distance);
  ~CameraView();
  std::string message(const legged::msg::SensorFrame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Standard base64 (RFC 4648, with padding).
std::string base64_encode(const std::vector<uint8_t>& bytes);

}  // namespace legged::launch::view
