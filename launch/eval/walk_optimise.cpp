#include "launch/eval/walk_optimise.h"

#include <cmath>
#include <cstdio>

#include "common/body/body_geometry.h"
#include "common/core/geometry.h"

namespace legged::eval {

namespace pw = legged::robot::pwalk;

namespace {

template <typename... Args>
std::string fmt(const char* format, Args... args) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

}  // namespace

const std::array<const char*, kWalkSearchDims>& walk_search_names() {
  static const std::array<const char*, kWalkSearchDims> names = {"pg",     "hf_mm",  "hb_mm",  "hdf_mm", "hdb_mm",
                                                                 "ffo_mm", "fso_mm", "bfo_mm", "bso_mm"};
  return names;
}

void walk_search_bounds(std::vector<double>* lower, std::vector<double>* upper) {
  *lower = {20, 50, 50, 5, 5, -20, 0, -70, 0};
  *upper = {120, 130, 140, 40, 40, 70, 50, 20, 50};
}

std::vector<double> to_search_vector(const pw::ParaWalkParams& p) {
  return {static_cast<double>(p.pg), p.hf_mm, p.hb_mm, p.hdf_mm, p.hdb_mm, p.ffo_mm, p.fso_mm, p.bfo_mm, p.bso_mm};
}

pw::ParaWalkParams from_search_vector(const std::vector<double>& x, const pw::ParaWalkParams& base) {
  pw::ParaWalkParams p = base;
  p.pg = std::max(5, static_cast<int>(std::lround(x[0] / 5.0)) * 5);
  p.hf_mm = x[1];
  p.hb_mm = x[2];
  p.hdf_mm = x[3];
  p.hdb_mm = x[4];
  p.ffo_mm = x[5];
  p.fso_mm = x[6];
  p.bfo_mm = x[7];
  p.bso_mm = x[8];
  return p;
}

std::string static_violation(const pw::ParaWalkParams& p, const WalkOptimiseSpec& spec) {
  const Status valid = pw::validate(p);
  if (!valid.ok()) return "invalid: " + valid.message();
  const double pitch_deg = rad_to_deg(body::body_pitch_rad(p.hf_mm, p.hb_mm));
  if (std::abs(pitch_deg) > spec.max_pitch_deg) return fmt("pitch %.1f deg beyond %.1f", pitch_deg, spec.max_pitch_deg);
  if (std::min(p.hf_mm, p.hb_mm) < spec.min_height_mm) {
    return fmt("body height %.1f mm below %.1f", std::min(p.hf_mm, p.hb_mm), spec.min_height_mm);
  }
  const double gap_mm = body::kShoulderToHipMm + p.ffo_mm - p.bfo_mm - std::abs(p.forward_cm) * 10.0;
  if (gap_mm < spec.min_leg_gap_mm) return fmt("front and rear paws %.1f mm apart, below %.1f", gap_mm, spec.min_leg_gap_mm);
  return "";
}

WalkCandidate evaluate_walk(const WalkEvalSetup& setup, const WalkOptimiseSpec& spec, const pw::ParaWalkParams& p) {
  WalkCandidate c;
  c.params = p;
  c.params.forward_cm = spec.forward_cm;
  c.params.left_cm = c.params.turn_ccw_deg = 0.0;
  c.violation = static_violation(c.params, spec);
  if (!c.violation.empty()) return c;
  WalkTrialSpec t;
  t.name = "optimise_forward";
  t.params = c.params;
  t.start = {-1.25, 0.0, 0.0};
  c.trial = run_walk_trial(setup, t);
  c.simulated = true;
  const WalkTrialResult& r = c.trial;
  if (!r.error.empty()) {
    c.violation = "the walk could not be simulated: " + r.error;
    return c;
  }
  const double frames = std::max(1.0, std::round(setup.measure_s / kTickS) * kSubstepsPerTick);
  c.clamped_fraction = r.clamped_frames / frames;
  if (spec.max_clamped_fraction >= 0.0 && c.clamped_fraction > spec.max_clamped_fraction + 1e-12) {
    c.violation = fmt("IK clamped %.1f %% of frames (reach, joint limits), beyond %.1f %%", 100.0 * c.clamped_fraction,
                      100.0 * spec.max_clamped_fraction);
  } else if (r.forward_cm_per_min <= 0.0) {
    c.violation = fmt("no forward progress (%.0f cm/min)", r.forward_cm_per_min);
  } else if (std::abs(r.left_cm_per_min) > spec.max_drift_fraction * r.forward_cm_per_min) {
    c.violation = fmt("sideways drift %.0f cm/min beyond %.0f", r.left_cm_per_min,
                      spec.max_drift_fraction * r.forward_cm_per_min);
  } else if (std::abs(r.turn_deg_per_s) > spec.max_turn_deg_per_s) {
    c.violation = fmt("turns %.2f deg/s beyond %.2f", r.turn_deg_per_s, spec.max_turn_deg_per_s);
  }
  c.feasible = c.violation.empty();
  return c;
}

WalkOptimiseResult optimise_walk(const WalkEvalSetup& setup, const WalkOptimiseSpec& spec, const EsSettings& es,
                                 const EsProgress& progress) {
  const pw::ParaWalkParams base = pw::default_params(spec.walk_type);
  WalkOptimiseResult out;
  WalkOptimiseSpec used = spec;
  if (used.max_clamped_fraction < 0.0) {
    WalkOptimiseSpec unlimited = spec;
    unlimited.max_clamped_fraction = 1.0;
    used.max_clamped_fraction = evaluate_walk(setup, unlimited, base).clamped_fraction;
  }
  out.max_clamped_fraction = used.max_clamped_fraction;
  out.seed_defaults = evaluate_walk(setup, used, base);
  std::vector<double> lower, upper;
  walk_search_bounds(&lower, &upper);
  const Objective f = [&](const std::vector<double>& x) -> std::optional<double> {
    const WalkCandidate c = evaluate_walk(setup, used, from_search_vector(x, base));
    if (!c.feasible) return std::nullopt;
    return -c.trial.forward_cm_per_min;
  };
  out.search = minimise_one_plus_one(f, to_search_vector(base), lower, upper, es, progress);
  out.best = evaluate_walk(setup, used, from_search_vector(out.search.best_x, base));
  return out;
}

}  // namespace legged::eval
