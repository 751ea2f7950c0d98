// The live view's WebSocket channel (/ws/match): every client gets the
// hello (the field), then the newest frame of the match (frame_shape.h) at
// most kFramePeriod apart, and, for the robot it asked for with
// {"camera": wire id} ({"camera": null} to stop), that robot's camera view
// (camera_view.h) at most kCameraPeriod apart. The robots' statuses (the
// beliefs) are read from the first {"beliefs": true} of any client on. Only the newest of each is
// ever pending for a client (ClientSession), so the page shows the newest
// state of a match of any speed and never falls behind.
//
// Threading: one publisher thread of its own builds the frames and the
// camera views (never a DDS thread, never a server worker); the channel's
// handlers only record what a client asked for. Destruction stops the
// publisher. `source` must outlive the channel.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "robot/perception/robots/robot_distance.h"
#include "launch/view/live_source.h"
#include "launch/view/view_endpoint.h"

namespace legged::robot::vision {
class ColourTable;
}

namespace legged::launch::view {

inline constexpr std::chrono::milliseconds kFramePeriod{40};
inline constexpr std::chrono::milliseconds kCameraPeriod{120};
// When no newer truth has come for this long, the newest is shown with what
// came of its tick (LatestState::Release::kNewestTruth)...
inline constexpr std::chrono::milliseconds kTruthStallRelease{1000};
// ...and for this long, the referee's samples of later ticks too (kEverything).
inline constexpr std::chrono::milliseconds kTruthLostRelease{3000};

class LiveChannel : public WebSocketChannel {
 public:
  LiveChannel(LiveSource& source, const FieldModel& field, const RobotModel& model,
              std::shared_ptr<const robot::vision::ColourTable> table, const robot::RobotDistanceFit& robot_distance);
  ~LiveChannel() override;

  void on_open(const std::shared_ptr<ClientSession>& session) override;
  void on_text(const std::shared_ptr<ClientSession>& session, const std::string& text) override;
  void on_close(const std::shared_ptr<ClientSession>& session) override;

  // Frames offered to clients so far (all clients together).
  uint64_t frames_offered() const { return frames_offered_.load(); }
  // Every client connected now has been handed (to its connection) a frame
  // of the finished match; true at once without clients.
  bool final_frame_sent();

 private:
  struct Client {
    std::shared_ptr<ClientSession> session;
    int camera = -1;  // wire id, -1: none
    bool has_frame = false;  // has been offered the newest frame
    bool beliefs = false;    // asked for the robots' beliefs
    bool has_final = false;  // has been offered a frame of the finished match
  };
  void publish_loop();

  LiveSource& source_;
  FieldModel field_;
  RobotModel model_;
  std::shared_ptr<const robot::vision::ColourTable> table_;
  robot::RobotDistanceFit robot_distance_;
  std::string hello_;
  std::mutex mu_;  // clients_
  std::map<int, Client> clients_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> frames_offered_{0};
  std::thread publisher_;
};

}  // namespace legged::launch::view
