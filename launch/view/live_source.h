// The live view's read-only DDS participant ("legged view"): reads
// WorldTruth, GameState and RefereeEvent into a LatestState from DDS's own
// receive threads (set_on_data callbacks); RobotStatus (six samples a tick)
// only once a page asked for the beliefs (watch_statuses()), and the
// SensorFrames only of the robots a page asked to see (the newest kept). It
// writes nothing, so it can neither steer nor slow the match: every topic
// it reads is either best effort or taken at once in the callback.
//
// Threading: callbacks run on DDS threads; watch_statuses(), watch_camera()
// and camera_frame_if_newer() may be called from any one other thread.
// Destruction closes the callbacks first (none runs after it).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/core/status.h"
#include "launch/view/latest_state.h"
#include "sensor.h"

namespace legged::launch::view {

class LiveSource {
 public:
  static Expected<std::unique_ptr<LiveSource>> create(int domain_id, const std::string& dds_profile);
  ~LiveSource();

  LatestState& state() { return state_; }
  // Starts reading RobotStatus (once; later calls do nothing).
  Status watch_statuses();
  // Starts reading robot `wire`'s SensorFrame topic (once; later calls do nothing).
  Status watch_camera(int wire);
  // The newest SensorFrame of robot `wire` when its tick is above *seen_tick
  // (then *seen_tick is set to it).
  std::optional<legged::msg::SensorFrame> camera_frame_if_newer(int wire, int64_t* seen_tick);

 private:
  struct Impl;
  LiveSource();
  LatestState state_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace legged::launch::view
