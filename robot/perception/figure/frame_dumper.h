// robot --dump DIR: every N-th camera frame as a Figure-7 PNG
// (frame_figure.h), named <robot>-tick<NNNNNN>.png, for looking at what the
// robot sees and debugging a colour table.
//
// REQUIRES: a directory (created if missing), N >= 1, the robot's name; per
//           tick the tick number, the camera frame's size, the image the
//           brain got (empty in blob mode) and the brain after its step
//           (labels, blobs, percepts).
// PROVIDES: a PNG for each tick with tick % N == 0. A write failure is
//           reported once on stderr and dumping stops; the robot plays on.
#pragma once

#include <cstdint>
#include <string>

#include "common/core/status.h"
#include "robot/core/robot_brain.h"

namespace legged::robot::figure {

class FrameDumper {
 public:
  FrameDumper(std::string dir, int every_n_frames, std::string robot_name);

  // Creates the directory; an error names it.
  Status open();
  // `trace` is the step's RobotOutputs::trace (its blobs and percepts).
  void after_step(int64_t tick, int width_px, int height_px, const CameraImage& image, const RobotBrain& brain,
                  const RobotTrace& trace);
  int written() const { return written_; }

 private:
  std::string dir_;
  int every_;
  std::string name_;
  bool failed_ = false;
  int written_ = 0;
};

}  // namespace legged::robot::figure
