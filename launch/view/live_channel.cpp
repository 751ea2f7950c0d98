#include "launch/view/live_channel.h"

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "launch/view/camera_view.h"
#include "launch/view/frame_shape.h"

namespace legged::launch::view {

LiveChannel::LiveChannel(LiveSource& source, const FieldModel& field, const RobotModel& model,
                         std::shared_ptr<const robot::vision::ColourTable> table,
                         const robot::RobotDistanceFit& robot_distance)
    : source_(source),
      field_(field),
      model_(model),
      table_(std::move(table)),
      robot_distance_(robot_distance),
      hello_(hello_message(FrameMode::kLive, field, nullptr)) {
  publisher_ = std::thread([this] { publish_loop(); });
}

LiveChannel::~LiveChannel() {
  stop_ = true;
  if (publisher_.joinable()) publisher_.join();
}

void LiveChannel::on_open(const std::shared_ptr<ClientSession>& session) {
  session->offer(FrameSlot::kInfo, hello_);
  std::lock_guard<std::mutex> lock(mu_);
  clients_[session->id()] = Client{session, -1};
}

void LiveChannel::on_text(const std::shared_ptr<ClientSession>& session, const std::string& text) {
  const nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
  if (!m.is_object()) return;  // not a request of ours: ignored
  std::lock_guard<std::mutex> lock(mu_);
  auto it = clients_.find(session->id());
  if (it == clients_.end()) return;
  if (m.contains("camera")) {
    int camera = m["camera"].is_number_integer() ? m["camera"].get<int>() : -1;
    it->second.camera = camera >= 0 && camera < kRobots ? camera : -1;
  }
  if (m.contains("beliefs") && m["beliefs"].is_boolean()) it->second.beliefs = m["beliefs"].get<bool>();
}

void LiveChannel::on_close(const std::shared_ptr<ClientSession>& session) {
  std::lock_guard<std::mutex> lock(mu_);
  clients_.erase(session->id());
}

bool LiveChannel::final_frame_sent() {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [id, c] : clients_) {
    if (!c.has_final || !c.session->slot_sent(FrameSlot::kState)) return false;
  }
  return true;
}

void LiveChannel::publish_loop() {
  using Clock = std::chrono::steady_clock;
  CameraView camera(field_, model_, table_, robot_distance_);
  uint64_t seen = 0;
  std::string last_frame;
  std::array<int64_t, kRobots> camera_seen;
  camera_seen.fill(-1);
  auto next_camera = Clock::now();
  int64_t truth_tick = -1;
  auto truth_since = Clock::now();
  while (!stop_) {
    const auto t0 = Clock::now();
    if (const int64_t tick = source_.state().tick(); tick != truth_tick || !source_.state().has_waiting()) {
      truth_tick = tick;
      truth_since = t0;
    } else if (t0 - truth_since >= kTruthLostRelease) {
      source_.state().release_waiting(LatestState::Release::kEverything);
    } else if (t0 - truth_since >= kTruthStallRelease) {
      source_.state().release_waiting(LatestState::Release::kNewestTruth);
    }
    std::vector<Client> clients;
    {
      std::lock_guard<std::mutex> lock(mu_);
      for (const auto& [id, c] : clients_) clients.push_back(c);
    }
    if (!clients.empty()) {
      for (const Client& c : clients) {
        if (c.beliefs) {
          source_.watch_statuses();
          break;
        }
      }
      // The state only moves forward, so a frame built after this reads
      // true is of the finished match.
      const bool finished = source_.state().finished();
      const bool newer = [&] {
        auto frame = source_.state().frame_if_newer(&seen);
        if (frame) last_frame = std::move(*frame);
        return frame.has_value();
      }();
      if (!last_frame.empty()) {
        for (const Client& c : clients) {
          if (!newer && c.has_frame) continue;
          c.session->offer(FrameSlot::kState, last_frame);
          ++frames_offered_;
        }
        std::lock_guard<std::mutex> lock(mu_);
        for (const Client& c : clients) {
          if (auto it = clients_.find(c.session->id()); it != clients_.end()) {
            it->second.has_frame = true;
            if (finished) it->second.has_final = true;
          }
        }
      }
      if (t0 >= next_camera) {
        next_camera = t0 + kCameraPeriod;
        std::array<bool, kRobots> wanted{};
        for (const Client& c : clients) {
          if (c.camera >= 0) wanted[static_cast<size_t>(c.camera)] = true;
        }
        for (int r = 0; r < kRobots; ++r) {
          if (!wanted[static_cast<size_t>(r)] || !source_.watch_camera(r).ok()) continue;
          auto f = source_.camera_frame_if_newer(r, &camera_seen[static_cast<size_t>(r)]);
          if (!f) continue;
          const std::string text = camera.message(*f);
          for (const Client& c : clients) {
            if (c.camera == r) c.session->offer(FrameSlot::kCamera, text);
          }
        }
      }
    }
    std::this_thread::sleep_until(t0 + kFramePeriod);
  }
}

}  // namespace legged::launch::view
