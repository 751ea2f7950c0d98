#include "robot/perception/figure/frame_dumper.h"

#include <cstdio>
#include <filesystem>
#include <utility>

#include "robot/perception/figure/frame_figure.h"

namespace legged::robot::figure {

FrameDumper::FrameDumper(std::string dir, int every_n_frames, std::string robot_name)
    : dir_(std::move(dir)), every_(every_n_frames < 1 ? 1 : every_n_frames), name_(std::move(robot_name)) {}

Status FrameDumper::open() {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    return Status::Error("--dump: " + dir_ + ": cannot create the directory" + (ec ? " (" + ec.message() + ")" : ""));
  }
  return Status::Ok();
}

void FrameDumper::after_step(int64_t tick, int width_px, int height_px, const CameraImage& image,
                             const RobotBrain& brain, const RobotTrace& trace) {
  if (failed_ || tick < 0 || tick % every_ != 0) return;
  FrameFigureInput in;
  const vision::LabelImageView labels = brain.last_labels();
  in.width_px = width_px;
  in.height_px = height_px;
  if (!image.empty()) {
    in.image = vision::YuvImageView{image.yuv.data(), image.width_px, image.height_px};
    in.labels = labels;
  }
  in.blobs = &trace.blobs;
  in.percepts = &trace.percepts;
  char file[96];
  std::snprintf(file, sizeof file, "/%s-tick%06lld.png", name_.c_str(), static_cast<long long>(tick));
  if (Status s = write_png_rgb(dir_ + file, frame_figure(in)); !s.ok()) {
    std::fprintf(stderr, "error: --dump: %s; no more frames are dumped\n", s.message().c_str());
    failed_ = true;
    return;
  }
  ++written_;
}

}  // namespace legged::robot::figure
