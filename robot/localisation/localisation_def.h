// How the robot localises (section `localisation` of a team config;
// docs/localisation.md). make_world_model (localised_world_model.h) builds
// the world model this names.
#pragma once

#include <string>

#include "common/config/config_reader.h"

namespace legged {

// Dead reckoning from the kick-off placement (the default), the seed's
// method (seed/seed_localiser.h) or Monte Carlo localisation
// (mcl/mcl_localiser.h).
enum class LocalisationMethod { kDeadReckoning, kSeed, kMcl };

// "dead_reckoning", "seed", "mcl"; parse returns false for anything else.
const char* localisation_method_name(LocalisationMethod m);
bool parse_localisation_method(const std::string& text, LocalisationMethod* out);

struct LocalisationDef {
  LocalisationMethod method = LocalisationMethod::kDeadReckoning;  // key method
  int mcl_particles = 300;  // MCL only
  // Key seed_improvements: the improvements beyond the report in the seed
  // method (seed/seed_localiser.h rules 3'-6': triangulation conditioning,
  // outlier gating, field clamp) and in the ball model both localisers use
  // (ball_model.h: a far sighting replaces the stored ball); false runs the
  // report's rules exactly.
  bool seed_improvements = true;
};

// Reads the keys method, mcl_particles and seed_improvements of `section`
// into *def (absent keys keep their values); an unknown method is an
// error naming the key. Errors are recorded in `section` and returned by
// its root's finish().
void read_config(ConfigMap section, LocalisationDef* def);

}  // namespace legged
