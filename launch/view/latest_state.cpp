#include "launch/view/latest_state.h"

#include <algorithm>
#include <iterator>

#include "common/core/referee_event_type.h"
#include "common/matchlog/wire_bodies.h"
#include "launch/view/live_bodies.h"

namespace legged::launch::view {

namespace {

// Inserts `sample` into `queue` kept in order of key(); equal keys stay in
// arrival order.
template <typename Sample, typename Key>
void insert_ordered(std::deque<Sample>* queue, const Sample& sample, Key key) {
  auto at = queue->end();
  while (at != queue->begin() && key(*std::prev(at)) > key(sample)) --at;
  queue->insert(at, sample);
}

}  // namespace

void LatestState::on_truth(const legged::msg::WorldTruth& truth) {
  std::lock_guard<std::mutex> lock(mu_);
  if (truth_ && truth.tick() <= truth_->tick()) return;
  newest_truth_tick_ = std::max<int64_t>(newest_truth_tick_, truth.tick());
  auto same = std::find_if(waiting_truths_.begin(), waiting_truths_.end(),
                           [&](const legged::msg::WorldTruth& w) { return w.tick() == truth.tick(); });
  if (same != waiting_truths_.end()) {
    *same = truth;  // the world's resend of a tick
  } else {
    insert_ordered(&waiting_truths_, truth, [](const legged::msg::WorldTruth& w) { return w.tick(); });
  }
  if (waiting_truths_.size() > kMaxWaiting) {
    show_locked(0);
    ++version_;
  }
  if (advance_locked()) ++version_;
}

void LatestState::on_game(const legged::msg::GameState& game) {
  std::lock_guard<std::mutex> lock(mu_);
  if (game.revision() <= newest_revision_ && game.tick() <= newest_game_tick_) return;  // a repeat
  newest_revision_ = std::max(newest_revision_, game.revision());
  newest_game_tick_ = std::max<int64_t>(newest_game_tick_, game.tick());
  if (game.state() == legged::msg::PLAY_STATE_FINISHED) final_game_heard_ = true;
  const bool shown_tick_or_before = truth_ ? game.tick() <= truth_->tick() : waiting_truths_.empty();
  if (shown_tick_or_before) {
    apply_game_locked(game);
    ++version_;
  } else {
    insert_ordered(&waiting_games_, game, [](const legged::msg::GameState& g) { return g.revision(); });
    if (waiting_games_.size() > kMaxWaiting) {
      apply_game_locked(waiting_games_.front());
      waiting_games_.pop_front();
      ++version_;
    }
  }
  if (advance_locked()) ++version_;
}

void LatestState::on_event(const legged::msg::RefereeEvent& e) {
  if (referee_event_type_from_name(e.type().to_string()) == RefereeEventType::kHeld) return;
  std::lock_guard<std::mutex> lock(mu_);
  const bool shown_tick_or_before = truth_ ? e.tick() <= truth_->tick() : waiting_truths_.empty();
  if (shown_tick_or_before) {
    apply_event_locked(e);
    ++version_;
    return;
  }
  insert_ordered(&waiting_events_, e, [](const legged::msg::RefereeEvent& x) { return x.tick(); });
  if (waiting_events_.size() > kMaxWaiting) {
    apply_event_locked(waiting_events_.front());
    waiting_events_.pop_front();
    ++version_;
  }
}

void LatestState::on_status(const legged::msg::RobotStatus& s) {
  if (s.robot_id() >= kRobots) return;
  std::lock_guard<std::mutex> lock(mu_);
  auto& slot = statuses_[s.robot_id()];
  if (slot && s.tick() < slot->tick()) return;
  slot = s;
  ++version_;
}

bool LatestState::known_at_locked(size_t i) const {
  const int64_t t = waiting_truths_[i].tick();
  // The referee's GameStates come in order, so one of a later tick means
  // every one of this tick or before has come.
  if (newest_game_tick_ > t) return true;
  if (final_game_heard_) return true;  // nothing comes after the final whistle
  // A later truth names the revision in force at its tick: the newest
  // published at this tick or before.
  return i + 1 < waiting_truths_.size() && waiting_truths_[i + 1].game_revision() <= newest_revision_;
}

bool LatestState::advance_locked() {
  for (size_t i = waiting_truths_.size(); i-- > 0;) {
    if (known_at_locked(i)) {
      show_locked(i);
      return true;
    }
  }
  return false;
}

void LatestState::show_locked(size_t i) {
  truth_ = waiting_truths_[i];
  waiting_truths_.erase(waiting_truths_.begin(), waiting_truths_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  apply_up_to_locked(truth_->tick());
}

void LatestState::apply_up_to_locked(int64_t tick) {
  while (!waiting_games_.empty() && waiting_games_.front().tick() <= tick) {
    apply_game_locked(waiting_games_.front());
    waiting_games_.pop_front();
  }
  while (!waiting_events_.empty() && waiting_events_.front().tick() <= tick) {
    apply_event_locked(waiting_events_.front());
    waiting_events_.pop_front();
  }
}

void LatestState::apply_game_locked(const legged::msg::GameState& game) {
  if (game_ && game.revision() <= game_->revision() && game.tick() <= game_->tick()) return;
  game_ = game;
  if (game.state() != legged::msg::PLAY_STATE_PLAYING) clock_.last_not_playing_tick = game.tick();
}

void LatestState::apply_event_locked(const legged::msg::RefereeEvent& e) {
  std::string key = std::to_string(e.tick()) + "|" + std::string(e.command_id()) + "|" + std::string(e.type()) + "|" +
                    std::string(e.detail()) + "|";
  for (auto id : e.robot_ids()) key += std::to_string(id) + ",";
  if (!event_keys_.insert(std::move(key)).second) return;
  events_.push_back(e);
  while (events_.size() > kFrameEvents) events_.pop_front();
  if (referee_event_type_from_name(e.type().to_string()) == RefereeEventType::kGoal && e.tick() > clock_.last_goal_tick) clock_.last_goal_tick = e.tick();
}

bool LatestState::finished() const {
  std::lock_guard<std::mutex> lock(mu_);
  return game_ && game_->state() == legged::msg::PLAY_STATE_FINISHED;
}

bool LatestState::has_waiting() const {
  std::lock_guard<std::mutex> lock(mu_);
  return !waiting_truths_.empty() || !waiting_games_.empty() || !waiting_events_.empty();
}

void LatestState::release_waiting(Release what) {
  std::lock_guard<std::mutex> lock(mu_);
  if (waiting_truths_.empty() && (what == Release::kNewestTruth || (waiting_games_.empty() && waiting_events_.empty()))) {
    return;
  }
  if (!waiting_truths_.empty()) show_locked(waiting_truths_.size() - 1);
  if (what == Release::kEverything) {
    for (const auto& g : waiting_games_) apply_game_locked(g);
    for (const auto& e : waiting_events_) apply_event_locked(e);
    waiting_games_.clear();
    waiting_events_.clear();
  }
  ++version_;
}

int64_t LatestState::tick() const {
  std::lock_guard<std::mutex> lock(mu_);
  return newest_truth_tick_;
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
