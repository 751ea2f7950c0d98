#include "common/config/team_config.h"

#include <filesystem>

#include "common/config/config_reader.h"
#include "common/core/geometry.h"

namespace legged {

const char* localisation_method_name(LocalisationMethod m) {
  switch (m) {
    case LocalisationMethod::kDeadReckoning: return "dead_reckoning";
    case LocalisationMethod::kSeed: return "seed";
    case LocalisationMethod::kMcl: return "mcl";
  }
  return "dead_reckoning";
}

bool parse_localisation_method(const std::string& text, LocalisationMethod* out) {
  for (LocalisationMethod m : {LocalisationMethod::kDeadReckoning, LocalisationMethod::kSeed, LocalisationMethod::kMcl}) {
    if (text == localisation_method_name(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const char* walk_motion_name(WalkMotion m) { return m == WalkMotion::kThin ? "thin" : "pwalk"; }

bool parse_walk_motion(const std::string& text, WalkMotion* out) {
  for (WalkMotion m : {WalkMotion::kPWalk, WalkMotion::kThin}) {
    if (text == walk_motion_name(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

const char* behaviour_kind_name(BehaviourKind k) { return k == BehaviourKind::kSeed ? "seed" : "simple"; }

bool parse_behaviour_kind(const std::string& text, BehaviourKind* out) {
  for (BehaviourKind k : {BehaviourKind::kSimple, BehaviourKind::kSeed}) {
    if (text == behaviour_kind_name(k)) {
      *out = k;
      return true;
    }
  }
  return false;
}

Expected<TeamConfig> TeamConfig::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  TeamConfig t;
  t.name = std::filesystem::path(path).stem().string();
  ConfigMap root = file->root();
  root.required("display_name", &t.display_name);

  ConfigMap walk = root.child("walk");
  double turn_deg = rad_to_deg(t.walk.max_turn_rad_per_step);
  int gait = t.walk.walk_type == WalkType::kFastTrot ? 0 : 1;
  walk.optional("walk_type", &gait, Range{0, 1})
      .optional("pg", &t.walk.pg, Range{5, 500})
      .optional("max_forward_m_per_step", &t.walk.max_forward_m_per_step, Range{0.0, 0.3})
      .optional("max_left_m_per_step", &t.walk.max_left_m_per_step, Range{0.0, 0.2})
      .optional("max_turn_deg_per_step", &turn_deg, Range{0.0, 90.0});
  t.walk.max_turn_rad_per_step = deg_to_rad(turn_deg);
  t.walk.walk_type = gait == 0 ? WalkType::kFastTrot : WalkType::kTrot;
  if (walk.has("profile")) {
    std::string profile;
    walk.required("profile", &profile);
    const std::filesystem::path team_dir = std::filesystem::path(path).parent_path();
    const bool is_file = profile.find('/') != std::string::npos ||
                         (profile.size() > 5 && profile.compare(profile.size() - 5, 5, ".yaml") == 0);
    const std::filesystem::path walk_file = is_file ? (std::filesystem::path(profile).is_absolute()
                                                           ? std::filesystem::path(profile)
                                                           : team_dir / profile)
                                                    : team_dir / ".." / "walks" / (profile + ".yaml");
    auto loaded = WalkProfile::load(walk_file.lexically_normal().string());
    if (!loaded) {
      walk.fail("profile", "'" + profile + "': " + loaded.status().message());
    } else {
      t.walk.profile = *loaded;
      t.walk.walk_type = loaded->walk_type;
      t.walk.pg = loaded->pg;
      if (loaded->max_forward_m_per_step && !walk.has("max_forward_m_per_step")) {
        t.walk.max_forward_m_per_step = *loaded->max_forward_m_per_step;
      }
    }
  }
  if (walk.has("motion")) {
    std::string motion;
    walk.required("motion", &motion);
    if (!parse_walk_motion(motion, &t.walk.motion)) {
      walk.fail("motion", "unknown motion '" + motion + "' (pwalk or thin)");
    }
  }
  if (t.walk.pg % 5 != 0) walk.fail("pg", "must be a positive multiple of 5");

  ConfigMap simple = root.child("simple_behaviour");
  simple.optional("behind_ball_m", &t.simple.behind_ball_m, Range{0.0, 1.0})
      .optional("aligned_rad", &t.simple.aligned_rad, Range{0.0, 3.2})
      .optional("search_turn_fraction", &t.simple.search_turn_fraction, Range{0.0, 1.0})
      .optional("reaction_ticks", &t.simple.reaction_ticks, Range{0, 250})
      .optional("ball_memory_s", &t.simple.ball_memory_s, Range{0.0, 60.0});

  ConfigMap loc = root.child("localisation");
  if (loc.has("method")) {
    std::string method;
    loc.required("method", &method);
    if (!parse_localisation_method(method, &t.localisation.method)) {
      loc.fail("method", "unknown method '" + method + "' (dead_reckoning, seed or mcl)");
    }
  }
  loc.optional("mcl_particles", &t.localisation.mcl_particles, Range{10, 20000})
      .optional("seed_improvements", &t.localisation.seed_improvements);

  ConfigMap comm = root.child("teamcomm");
  comm.optional("send_every_ticks", &t.teamcomm.send_every_ticks, Range{1, 250})
      .optional("stale_after_ticks", &t.teamcomm.stale_after_ticks, Range{1, 2500});

  ConfigMap beh = root.child("behaviour");
  if (beh.has("kind")) {
    std::string kind;
    beh.required("kind", &kind);
    if (!parse_behaviour_kind(kind, &t.behaviour.kind)) {
      beh.fail("kind", "unknown behaviour '" + kind + "' (seed or simple)");
    }
  }
  BehaviourDef& b = t.behaviour;
  beh.optional("approach_speed_fraction", &b.approach_speed_fraction, Range{0.1, 1.0})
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
    beh.fail("goalie_clear_end_m", "must not be less than goalie_clear_start_m");
  }

  Status s = root.finish();
  if (!s.ok()) return s;
  return t;
}

}  // namespace legged
