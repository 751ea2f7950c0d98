#include "robot/behaviour/behaviour_def.h"

#include <array>

#include "common/core/enum_names.h"

namespace legged {

const char* behaviour_kind_name(BehaviourKind k) { return k == BehaviourKind::kSeed ? "seed" : "simple"; }

bool parse_behaviour_kind(const std::string& text, BehaviourKind* out) {
  const auto k = enum_from_name(std::array{BehaviourKind::kSimple, BehaviourKind::kSeed}, behaviour_kind_name, text);
  if (k) *out = *k;
  return k.has_value();
}

void read_config(ConfigMap section, BehaviourDef* def) {
  optional_choice(section, "kind", parse_behaviour_kind, &def->kind, "behaviour", "seed or simple");
  BehaviourDef& b = *def;
  section.optional("approach_speed_fraction", &b.approach_speed_fraction, Range{0.1, 1.0})
      .optional("kick_heading_deg", &b.kick_heading_deg, Range{1.0, 90.0})
      .optional("kick_align_steps", &b.kick_align_steps, Range{0, 10})
      .optional("kick_range_m", &b.kick_range_m, Range{0.1, 2.0})
      .optional("kick_aim_deg", &b.kick_aim_deg, Range{1.0, 180.0})
      .optional("kick_enabled", &b.kick_enabled)
      .optional("behind_ball_m", &b.behind_ball_m, Range{0.05, 1.0})
      .optional("circle_radius_m", &b.circle_radius_m, Range{0.05, 1.0})
      .optional("dribble_heading_deg", &b.dribble_heading_deg, Range{1.0, 90.0})
      .optional("dribble_range_m", &b.dribble_range_m, Range{0.05, 2.0})
      .optional("dribble_blind_ticks", &b.dribble_blind_ticks, Range{0, 250})
      .optional("dribble_knock_ticks", &b.dribble_knock_ticks, Range{0, 250})
      .optional("bunt_side_gain", &b.bunt_side_gain, Range{0.0, 2.0})
      .optional("teammate_backoff_m", &b.teammate_backoff_m, Range{0.0, 1.0})
      .optional("backoff_ignore_ball_m", &b.backoff_ignore_ball_m, Range{0.0, 2.0})
      .optional("find_turn_deg", &b.find_turn_deg, Range{5.0, 180.0})
      .optional("find_turns", &b.find_turns, Range{0, 50})
      .optional("charge_line_up_deg", &b.charge_line_up_deg, Range{1.0, 180.0})
      .optional("penalty_fence", &b.penalty_fence)
      .optional("penalty_fence_margin_m", &b.penalty_fence_margin_m, Range{0.0, 1.0})
      .optional("goalie_defend_radius_m", &b.goalie_defend_radius_m, Range{0.1, 1.5})
      .optional("goalie_clear_start_m", &b.goalie_clear_start_m, Range{0.1, 3.0})
      .optional("goalie_clear_end_m", &b.goalie_clear_end_m, Range{0.1, 3.5})
      .optional("call_ball", &b.call_ball)
      .optional("call_hysteresis_s", &b.call_hysteresis_s, Range{0.0, 10.0});
  if (b.goalie_clear_end_m < b.goalie_clear_start_m) {
    section.fail("goalie_clear_end_m", "must not be less than goalie_clear_start_m");
  }
  if (b.kind == BehaviourKind::kSimple) {
    for (const std::string& key : section.keys()) {
      if (key != "kind") section.fail(key, "read only by the seed behaviour (kind is simple)");
    }
  }
}

}  // namespace legged
