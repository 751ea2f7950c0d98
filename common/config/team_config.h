// A team's configuration (configs/teams/<name>.yaml). Teams differ only by
// these files, never by code forks. Each section belongs to one stage of the
// robot; later capabilities add sections, all optional with defaults.
#pragma once

#include <string>

#include "common/core/status.h"

namespace legged {

// How the team walks, as PWalk parameters would give it (seed appendix:
// "a step" is one half locus cycle of PG x 8 ms).
struct TeamWalkDef {
  int walk_type = 1;                    // 0 fast trot, 1 trot
  int pg = 80;                          // points on the ground per step
  double max_forward_m_per_step = 0.09; // about 850 cm/min at PG 80
  double max_left_m_per_step = 0.04;
  double max_turn_rad_per_step = 0.6981;  // 40 degrees
  double step_period_s() const { return pg * 0.008; }
};

// The foundation's simple behaviour: find the ball, walk at it, push it
// toward the target goal. Replaced by the seed's roles later.
struct SimpleBehaviourDef {
  double behind_ball_m = 0.18;          // approach point behind the ball
  double aligned_rad = 0.45;            // ball and target goal this close in bearing: push
  double search_turn_fraction = 0.6;    // of max turn, while looking for the ball
  double reaction_ticks = 0;            // ticks the team reacts late by (McGill)
  double ball_memory_s = 1.5;           // keep walking at a ball unseen this long
};

// How the robot localises (robot/localisation/localised_world_model.h).
// Absent section: dead reckoning from the kick-off placement (the
// foundation's model). Unknown methods are a load error naming the key.
enum class LocalisationMethod { kDeadReckoning, kSeed, kMcl };

// "dead_reckoning", "seed", "mcl"; parse returns false for anything else.
const char* localisation_method_name(LocalisationMethod m);
bool parse_localisation_method(const std::string& text, LocalisationMethod* out);

struct LocalisationDef {
  LocalisationMethod method = LocalisationMethod::kDeadReckoning;
  int mcl_particles = 300;              // MCL only
};

struct TeamConfig {
  std::string name;           // file stem, e.g. "unsw"
  std::string display_name;   // e.g. "UNSW United"
  TeamWalkDef walk;
  SimpleBehaviourDef simple;
  LocalisationDef localisation;

  static Expected<TeamConfig> load(const std::string& path);
};

}  // namespace legged
