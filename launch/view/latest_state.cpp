#include "launch/view/latest_state.h"

#include "common/matchlog/wire_bodies.h"
#include "launch/view/live_bodies.h"
#include "referee/app/tick_gate.h"

namespace legged::launch::view {

void LatestState::on_truth(const legged::msg::WorldTruth& truth) {
  std::lock_guard<std::mutex> lock(mu_);
  if (truth_ && truth.tick() < truth_->tick()) return;
  truth_ = truth;
  ++version_;
}

void LatestState::on_game(const legged::msg::GameState& game) {
  std::lock_guard<std::mutex> lock(mu_);
  if (game_ && game.revision() <= game_->revision() && game.tick() <= game_->tick()) return;
  game_ = game;
  if (game.state() != legged::msg::PLAY_STATE_PLAYING) clock_.last_not_playing_tick = game.tick();
  ++version_;
}

void LatestState::on_event(const legged::msg::RefereeEvent& e) {
  if (e.type() == referee::kHeldEvent) return;
  std::string key = std::to_string(e.tick()) + "|" + std::string(e.command_id()) + "|" + std::string(e.type()) + "|" +
                    std::string(e.detail()) + "|";
  for (auto id : e.robot_ids()) key += std::to_string(id) + ",";
  std::lock_guard<std::mutex> lock(mu_);
  if (!event_keys_.insert(std::move(key)).second) return;
  events_.push_back(e);
  while (events_.size() > kFrameEvents) events_.pop_front();
  if (std::string(e.type()) == "goal" && e.tick() > clock_.last_goal_tick) clock_.last_goal_tick = e.tick();
  ++version_;
}

void LatestState::on_status(const legged::msg::RobotStatus& s) {
  if (s.robot_id() >= kRobots) return;
  std::lock_guard<std::mutex> lock(mu_);
  auto& slot = statuses_[s.robot_id()];
  if (slot && s.tick() < slot->tick()) return;
  slot = s;
  ++version_;
}

int64_t LatestState::tick() const {
  std::lock_guard<std::mutex> lock(mu_);
  return truth_ ? truth_->tick() : -1;
}

std::optional<std::string> LatestState::frame_if_newer(uint64_t* seen) {
  std::optional<legged::msg::WorldTruth> truth;
  std::optional<legged::msg::GameState> game;
  std::deque<legged::msg::RefereeEvent> events;
  std::array<std::optional<legged::msg::RobotStatus>, kRobots> statuses;
  ClockContext clock;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (version_ == *seen) return std::nullopt;
    *seen = version_;
    truth = truth_;
    game = game_;
    events = events_;
    statuses = statuses_;
    clock = clock_;
  }
  FrameParts p;
  p.tick = truth ? truth->tick() : (game ? game->tick() : -1);
  if (truth) p.truth = matchlog::truth_body(*truth).dump();
  nlohmann::json g = game ? game_body(*game) : nlohmann::json();
  if (!g.is_null()) p.game = g.dump();
  p.clock_s = clock_at(g, p.tick, clock);
  for (int i = 0; i < kRobots; ++i) {
    if (statuses[static_cast<size_t>(i)]) p.statuses[static_cast<size_t>(i)] = matchlog::robot_status_body(*statuses[static_cast<size_t>(i)]).dump();
  }
  for (const auto& e : events) p.events.push_back(event_body(e).dump());
  return frame_text(FrameMode::kLive, p);
}

}  // namespace legged::launch::view
