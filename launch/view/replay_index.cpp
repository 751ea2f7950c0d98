#include "launch/view/replay_index.h"

#include <algorithm>

#include "common/core/referee_event_type.h"

namespace legged::launch::view {

using nlohmann::json;
using matchlog::RecordKind;

namespace {

// The newest tick in a sorted vector that is <= tick (-1: none).
int64_t newest_at_or_before(const std::vector<int64_t>& v, int64_t tick) {
  auto it = std::upper_bound(v.begin(), v.end(), tick);
  return it == v.begin() ? -1 : *std::prev(it);
}

template <class T>
void keep_sorted(std::vector<std::pair<int64_t, T>>* v) {
  std::stable_sort(v->begin(), v->end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

}  // namespace

Expected<ReplayIndex> ReplayIndex::build(const std::vector<matchlog::LogRecord>& records) {
  ReplayIndex x;
  json events = json::array();
  json meta = nullptr;
  for (const matchlog::LogRecord& r : records) {
    const json& b = r.body;
    switch (r.kind) {
      case RecordKind::kMeta:
        meta = b;
        break;
      case RecordKind::kTruth:
        x.truths_.emplace_back(b.value("tick", r.tick), b.dump());
        break;
      case RecordKind::kGameState: {
        if (!b.contains("game") || !b["game"].is_object()) break;
        const json& g = b["game"];
        const int64_t t = g.value("tick", r.tick);
        x.games_.emplace_back(t, g.dump());
        x.game_objects_.push_back(g);
        if (g.value("state", std::string()) != "playing") x.not_playing_ticks_.push_back(t);
        break;
      }
      case RecordKind::kEvent: {
        const int64_t t = b.value("tick", r.tick);
        x.events_.emplace_back(t, b.dump());
        const std::string type = b.value("type", std::string());
        if (referee_event_type_from_name(type) == RefereeEventType::kGoal) x.goal_ticks_.push_back(t);
        events.push_back({{"tick", t}, {"type", type}, {"detail", b.value("detail", std::string())}});
        break;
      }
      case RecordKind::kRobotStatus: {
        const int id = b.value("id", -1);
        if (id >= 0 && id < kRobots) x.statuses_[static_cast<size_t>(id)].emplace_back(b.value("tick", r.tick), b.dump());
        break;
      }
    }
  }
  if (x.truths_.empty()) return Status::Error("the log has no truth records: nothing to replay");
  keep_sorted(&x.truths_);
  keep_sorted(&x.events_);
  for (auto& s : x.statuses_) keep_sorted(&s);
  std::sort(x.goal_ticks_.begin(), x.goal_ticks_.end());
  std::sort(x.not_playing_ticks_.begin(), x.not_playing_ticks_.end());
  // games_ and game_objects_ are parallel: sort them together (they come in
  // tick order from any log; a stable sort keeps equal ticks in order).
  std::vector<size_t> order(x.games_.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x.games_[a].first < x.games_[b].first; });
  std::vector<TickText> games;
  std::vector<json> objects;
  for (size_t i : order) {
    games.push_back(x.games_[i]);
    objects.push_back(x.game_objects_[i]);
  }
  x.games_ = std::move(games);
  x.game_objects_ = std::move(objects);
  x.timeline_ = {{"first_tick", x.first_tick()}, {"last_tick", x.last_tick()}, {"meta", meta}, {"events", events}};
  return x;
}

const ReplayIndex::TickText* ReplayIndex::at_or_before(const std::vector<TickText>& v, int64_t tick) {
  auto it = std::upper_bound(v.begin(), v.end(), tick, [](int64_t t, const TickText& e) { return t < e.first; });
  return it == v.begin() ? nullptr : &*std::prev(it);
}

std::string ReplayIndex::frame_at(int64_t tick) const {
  tick = std::clamp(tick, first_tick(), last_tick());
  FrameParts p;
  p.tick = tick;
  if (const TickText* t = at_or_before(truths_, tick)) p.truth = t->second;
  auto g = std::upper_bound(games_.begin(), games_.end(), tick, [](int64_t t, const TickText& e) { return t < e.first; });
  if (g != games_.begin()) {
    const size_t i = static_cast<size_t>(std::prev(g) - games_.begin());
    p.game = games_[i].second;
    const ClockContext context{newest_at_or_before(goal_ticks_, tick), newest_at_or_before(not_playing_ticks_, tick)};
    p.clock_s = clock_at(game_objects_[i], tick, context);
  }
  for (int r = 0; r < kRobots; ++r) {
    if (const TickText* s = at_or_before(statuses_[static_cast<size_t>(r)], tick)) p.statuses[static_cast<size_t>(r)] = s->second;
  }
  auto e = std::upper_bound(events_.begin(), events_.end(), tick, [](int64_t t, const TickText& x) { return t < x.first; });
  const auto from = (e - events_.begin()) > static_cast<std::ptrdiff_t>(kFrameEvents) ? e - kFrameEvents : events_.begin();
  for (auto it = from; it != e; ++it) p.events.push_back(it->second);
  return frame_text(FrameMode::kReplay, p);
}

}  // namespace legged::launch::view
