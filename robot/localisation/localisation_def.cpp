#include "robot/localisation/localisation_def.h"

#include <array>

#include "common/core/enum_names.h"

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
  constexpr std::array kAll{LocalisationMethod::kDeadReckoning, LocalisationMethod::kSeed, LocalisationMethod::kMcl};
  const auto m = enum_from_name(kAll, localisation_method_name, text);
  if (m) *out = *m;
  return m.has_value();
}

void read_config(ConfigMap section, LocalisationDef* def) {
  optional_choice(section, "method", parse_localisation_method, &def->method, "method", "dead_reckoning, seed or mcl");
  section.optional("mcl_particles", &def->mcl_particles, Range{10, 20000})
      .optional("seed_improvements", &def->seed_improvements);
}

}  // namespace legged
