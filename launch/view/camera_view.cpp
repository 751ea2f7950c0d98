#include "launch/view/camera_view.h"

#include <nlohmann/json.hpp>

#include "robot/app/robot_msg.h"
#include "robot/perception/figure/frame_figure.h"
#include "robot/perception/perceive.h"
#include "robot/vision/frame_vision.h"

namespace legged::launch::view {

using nlohmann::json;

namespace {

constexpr int kFigureScale = 3;

json object_json(const char* what, const robot::ObjectPercept& p) {
  return {{"what", what}, {"distance_m", p.distance_m}, {"bearing_rad", p.bearing_rad}, {"confidence", p.confidence}};
}

}  // namespace

struct CameraView::Impl {
  FieldModel field;
  RobotModel model;
  std::shared_ptr<const robot::vision::ColourTable> table;
  robot::RobotDistanceFit robot_distance;
  std::unique_ptr<robot::vision::FrameVision> vision;
};

CameraView::CameraView(const FieldModel& field, const RobotModel& model,
                       std::shared_ptr<const robot::vision::ColourTable> table,
                       const robot::RobotDistanceFit& robot_distance)
    : impl_(std::make_unique<Impl>(Impl{field, model, table, robot_distance, nullptr})) {
  if (table) impl_->vision = std::make_unique<robot::vision::FrameVision>(table);
}

CameraView::~CameraView() = default;

std::string CameraView::message(const legged::msg::SensorFrame& frame) {
  json out{{"kind", "camera"}, {"robot", frame.robot_id()}, {"tick", frame.tick()}};
  robot::RobotInputs in;
  std::string why;
  if (!robot::from_sensor_frame(frame, &in, &why)) {
    out["error"] = "a malformed frame: " + why;
    return out.dump();
  }
  const bool image_mode = !in.image.empty();
  robot::figure::FrameFigureInput fig;
  fig.width_px = frame.camera().width_px();
  fig.height_px = frame.camera().height_px();
  const BlobList* blobs = &in.blobs;
  if (image_mode) {
    if (!impl_->vision) {
      out["error"] = "no colour table to classify the image (see robot --colour-table)";
      return out.dump();
    }
    fig.image = robot::vision::YuvImageView{in.image.yuv.data(), in.image.width_px, in.image.height_px};
    blobs = &impl_->vision->process(fig.image);
    fig.labels = impl_->vision->labels();
  }
  const robot::Percepts percepts = robot::perceive(*blobs, in.joints, impl_->model, impl_->field, impl_->robot_distance);
  fig.blobs = blobs;
  fig.percepts = &percepts;
  auto png = robot::figure::encode_png_rgb(robot::figure::frame_figure(fig, kFigureScale));
  if (!png) {
    out["error"] = png.status().message();
    return out.dump();
  }
  out["mode"] = image_mode ? "image" : "blobs";
  out["width_px"] = fig.width_px;
  out["height_px"] = fig.height_px;
  out["png"] = base64_encode(*png);
  json jb = json::array();
  for (const Blob& b : *blobs) {
    jb.push_back({{"colour", colour_class_name(b.colour)}, {"x_min_px", b.x_min_px}, {"y_min_px", b.y_min_px},
                  {"x_max_px", b.x_max_px}, {"y_max_px", b.y_max_px}, {"pixels", b.pixel_count}});
  }
  out["blobs"] = jb;
  json objects = json::array();
  if (percepts.ball.seen) objects.push_back(object_json("ball", percepts.ball));
  if (percepts.yellow_goal.seen) objects.push_back(object_json("yellow goal", percepts.yellow_goal));
  if (percepts.blue_goal.seen) objects.push_back(object_json("blue goal", percepts.blue_goal));
  for (const auto& b : percepts.beacons) {
    if (b.object.seen && b.beacon_index >= 0 && b.beacon_index < static_cast<int>(impl_->field.beacons().size())) {
      objects.push_back(object_json(("beacon " + impl_->field.beacons()[static_cast<size_t>(b.beacon_index)].name).c_str(),
                                    b.object));
    }
  }
  for (const auto& r : percepts.robots) {
    if (r.object.seen) objects.push_back(object_json(r.team == TeamColour::kRed ? "red robot" : "blue robot", r.object));
  }
  out["objects"] = objects;
  return out.dump();
}

std::string base64_encode(const std::vector<uint8_t>& bytes) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (i < bytes.size()) {
    uint32_t v = uint32_t{bytes[i]} << 16;
    if (i + 1 < bytes.size()) v |= uint32_t{bytes[i + 1]} << 8;
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

}  // namespace legged::launch::view
