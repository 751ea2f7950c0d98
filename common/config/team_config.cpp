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

Expected<TeamConfig> TeamConfig::load(const std::string& path) {
  auto file = ConfigFile::load(path);
  if (!file) return file.status();
  TeamConfig t;
  t.name = std::filesystem::path(path).stem().string();
  ConfigMap root = file->root();
  root.required("display_name", &t.display_name);

  ConfigMap walk = root.child("walk");
  double turn_deg = rad_to_deg(t.walk.max_turn_rad_per_step);
  walk.optional("walk_type", &t.walk.walk_type, Range{0, 1})
      .optional("pg", &t.walk.pg, Range{5, 500})
      .optional("max_forward_m_per_step", &t.walk.max_forward_m_per_step, Range{0.0, 0.3})
      .optional("max_left_m_per_step", &t.walk.max_left_m_per_step, Range{0.0, 0.2})
      .optional("max_turn_deg_per_step", &turn_deg, Range{0.0, 90.0});
  t.walk.max_turn_rad_per_step = deg_to_rad(turn_deg);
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
  loc.optional("mcl_particles", &t.localisation.mcl_particles, Range{10, 20000});

  Status s = root.finish();
  if (!s.ok()) return s;
  return t;
}

}  // namespace legged
