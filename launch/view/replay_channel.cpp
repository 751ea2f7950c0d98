#include "launch/view/replay_channel.h"

#include <nlohmann/json.hpp>

namespace legged::launch::view {

ReplayChannel::ReplayChannel(const ReplayIndex& index, const FieldModel& field)
    : index_(index), hello_(hello_message(FrameMode::kReplay, field, index.timeline())) {}

void ReplayChannel::on_open(const std::shared_ptr<ClientSession>& session) {
  session->offer(FrameSlot::kInfo, hello_);
  session->offer(FrameSlot::kState, index_.frame_at(index_.first_tick()));
}

void ReplayChannel::on_text(const std::shared_ptr<ClientSession>& session, const std::string& text) {
  const nlohmann::json m = nlohmann::json::parse(text, nullptr, false);
  if (!m.is_object() || !m.contains("seek") || !m["seek"].is_number()) return;  // not a request of ours
  session->offer(FrameSlot::kState, index_.frame_at(m["seek"].get<int64_t>()));
}

}  // namespace legged::launch::view
