// The walk search behind `legged walk-optimise` (the seed's "future work":
// machine learning of walk parameters): PG and the stance (hF, hB, hdF,
// hdB, ffO, fsO, bfO, bsO) of one walk type searched in simulation for the
// fastest forward walk that stays stable, by the (1+1)-ES of
// walk_optimise_es.h started from the appendix table's defaults.
//
// REQUIRES: a WalkEvalSetup (world leg model, seed, measured seconds) and
//           a WalkOptimiseSpec (walk type, stride, constraints).
// PROVIDES: evaluate_walk(): one candidate, a walk-eval forward trial
//           (walk_eval.h) at the spec's stride, with its speed and the first
//           constraint it breaks; optimise_walk(): the seed defaults'
//           candidate, the best found, and the search's record.
//
// CONSTRAINTS (a candidate breaking one is infeasible, never accepted):
//   - pwalk::validate() accepts it (ranges, PG a multiple of 5);
//   - body pitch |asin((hB - hF) / 130 mm)| <= max_pitch_deg and both
//     heights >= min_height_mm (the body stays level and off the carpet);
//   - leg interference: on each side the front paw's rearmost stroke point
//     stays min_leg_gap_mm ahead of the rear paw's foremost one (in a trot
//     they meet there at the same instant): 130 + ffO - bfO - stride >= gap;
//   - joint limits and reach: the fraction of measured frames in which IK
//     had to clamp a paw target (the leg cannot reach it) is at most
//     max_clamped_fraction; by default (< 0) the seed defaults' own
//     fraction, as the appendix's fast trot at full stride already asks
//     for paws beyond reach in most frames (it walks, losing some stride);
//     a candidate may not lean on clamping more than the seed's walk does;
//   - straight: sideways drift <= max_drift_fraction of the forward speed
//     and |turn| <= max_turn_deg_per_s (ground truth).
// OBJECTIVE: minimise -forward speed (cm/min, ground truth). Every
// evaluation uses the same world seed (common random numbers), so the
// objective is deterministic and candidates compare on the same slip.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "launch/eval/walk_eval.h"
#include "launch/eval/walk_optimise_es.h"
#include "robot/motion/pwalk/para_walk_params.h"

namespace legged::eval {

struct WalkOptimiseSpec {
  WalkType walk_type = WalkType::kFastTrot;  // a gait
  double forward_cm = 10.0;         // stride per step (validate()'s maximum)
  double max_pitch_deg = 20.0;
  double min_height_mm = 50.0;
  double min_leg_gap_mm = 30.0;
  double max_drift_fraction = 0.05;
  double max_turn_deg_per_s = 2.0;
  double max_clamped_fraction = -1.0;  // < 0: the seed defaults' (optimise_walk)
};

// The searched parameters, in this order.
constexpr int kWalkSearchDims = 9;
const std::array<const char*, kWalkSearchDims>& walk_search_names();  // "pg", "hf_mm", ...
// The search box (PG 20..120, heights 50..130/140, lifts 5..40 mm, home
// offsets around the table's).
void walk_search_bounds(std::vector<double>* lower, std::vector<double>* upper);
std::vector<double> to_search_vector(const robot::pwalk::ParaWalkParams& p);
// base with the vector's PG (rounded to a multiple of 5) and stance, and
// the spec's stride.
robot::pwalk::ParaWalkParams from_search_vector(const std::vector<double>& x, const robot::pwalk::ParaWalkParams& base);

struct WalkCandidate {
  robot::pwalk::ParaWalkParams params;
  bool feasible = false;
  std::string violation;            // the first constraint broken ("" when feasible)
  bool simulated = false;           // the static checks passed and the trial ran
  WalkTrialResult trial;
  double clamped_fraction = 0.0;    // of the measured frames
};

// The checks that need no simulation ("" when all pass).
std::string static_violation(const robot::pwalk::ParaWalkParams& p, const WalkOptimiseSpec& spec);
WalkCandidate evaluate_walk(const WalkEvalSetup& setup, const WalkOptimiseSpec& spec,
                            const robot::pwalk::ParaWalkParams& p);

struct WalkOptimiseResult {
  double max_clamped_fraction = 0.0;  // the limit the search used
  WalkCandidate seed_defaults;
  WalkCandidate best;
  EsResult search;
};

WalkOptimiseResult optimise_walk(const WalkEvalSetup& setup, const WalkOptimiseSpec& spec, const EsSettings& es,
                                 const EsProgress& progress = nullptr);

}  // namespace legged::eval
