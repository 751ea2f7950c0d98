#include "launch/view/frame_shape.h"

#include <algorithm>

#include "common/core/colour_class.h"
#include "common/core/timing.h"

namespace legged::launch::view {

using nlohmann::json;

std::string frame_text(FrameMode mode, const FrameParts& p) {
  auto or_null = [](const std::string& s) -> const std::string& {
    static const std::string kNull = "null";
    return s.empty() ? kNull : s;
  };
  std::string out = "{\"kind\":\"frame\",\"mode\":\"";
  out += mode == FrameMode::kLive ? "live" : "replay";
  out += "\",\"tick\":" + std::to_string(p.tick);
  out += ",\"truth\":" + or_null(p.truth);
  out += ",\"game\":" + or_null(p.game);
  out += ",\"clock_s\":" + json(p.clock_s).dump();
  out += ",\"statuses\":[";
  for (int i = 0; i < kRobots; ++i) {
    if (i) out += ",";
    out += or_null(p.statuses[static_cast<size_t>(i)]);
  }
  out += "],\"events\":[";
  for (size_t i = 0; i < p.events.size(); ++i) {
    if (i) out += ",";
    out += p.events[i];
  }
  out += "]}";
  return out;
}

double clock_at(const json& game, int64_t tick, const ClockContext& c) {
  if (!game.is_object()) return 0.0;
  const double remaining = game.value("half_remaining_s", 0.0);
  const int64_t game_tick = game.value("tick", int64_t{-1});
  const bool celebrating = c.last_goal_tick >= 0 && c.last_goal_tick > c.last_not_playing_tick;
  const bool runs = game.value("state", std::string()) == "playing" && !game.value("paused", false) && !celebrating;
  if (!runs || tick <= game_tick) return remaining;
  return std::max(0.0, remaining - static_cast<double>(tick - game_tick) * kTickS);
}

json field_json(const FieldModel& field) {
  const FieldDef& d = field.def();
  json border = json::array();
  for (const Vec2& p : field.border_m()) border.push_back({p.x, p.y});
  json beacons = json::array();
  for (const Beacon& b : field.beacons()) {
    beacons.push_back({{"name", b.name}, {"x_m", b.position_m.x}, {"y_m", b.position_m.y},
                       {"top", colour_class_name(b.top)}, {"bottom", colour_class_name(b.bottom)}});
  }
  return json{{"length_m", d.length_m},
              {"width_m", d.width_m},
              {"goal_width_m", d.goal_width_m},
              {"goal_depth_m", d.goal_depth_m},
              {"penalty_depth_m", d.penalty_depth_m},
              {"penalty_width_m", d.penalty_width_m},
              {"ball_diameter_m", d.ball_diameter_m},
              {"beacon_diameter_m", d.beacon_diameter_m},
              {"border", border},
              {"beacons", beacons},
              {"view_margin_m", kViewMarginM}};
}

std::string hello_message(FrameMode mode, const FieldModel& field, const json& timeline) {
  return json{{"kind", "hello"},
              {"mode", mode == FrameMode::kLive ? "live" : "replay"},
              {"field", field_json(field)},
              {"timeline", timeline}}
      .dump();
}

}  // namespace legged::launch::view
