// `legged walk-optimise` (contract in walk_optimise_command.h).
#include "launch/eval/walk_optimise_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "robot/motion/walk_profile.h"
#include "launch/eval/walk_calibration.h"
#include "launch/eval/walk_optimise.h"

namespace legged::launch {

namespace {

namespace pw = legged::robot::pwalk;

nlohmann::json params_json(const pw::ParaWalkParams& p) {
  const std::vector<double> x = eval::to_search_vector(p);
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < eval::kWalkSearchDims; ++i) j[eval::walk_search_names()[i]] = x[i];
  j["pg"] = p.pg;
  j["forward_cm"] = p.forward_cm;
  return j;
}

void print_candidate(const char* label, const eval::WalkCandidate& c) {
  std::printf("%-13s %7.0f cm/min  PG %3d  hF %5.1f hB %5.1f hdF %4.1f hdB %4.1f ffO %5.1f fsO %4.1f bfO %5.1f "
              "bsO %4.1f  clamped %4.1f %%  %s\n",
              label, c.trial.forward_cm_per_min, c.params.pg, c.params.hf_mm, c.params.hb_mm, c.params.hdf_mm,
              c.params.hdb_mm, c.params.ffo_mm, c.params.fso_mm, c.params.bfo_mm, c.params.bso_mm,
              100.0 * c.clamped_fraction, c.feasible ? "stable" : ("INFEASIBLE: " + c.violation).c_str());
}

}  // namespace

void add_walk_optimise_options(CLI::App& sub, WalkOptimiseOptions& o) {
  sub.description(
      "search PG and the stance (hF, hB, hdF, hdB, ffO, fsO, bfO, bsO) of a walk type in simulation for the\n"
      "fastest forward walk that stays stable (body pitch and height, front/rear paw gap, no IK clamping,\n"
      "little drift or turn), by a seeded (1+1) evolution strategy from the appendix defaults; each\n"
      "evaluation is a walk-eval forward trial with bodies moved by their legs (docs/locomotion.md)");
  sub.add_option("--walk-type", o.walk_type, "0 fast trot, 1 trot")->check(CLI::Range(0, 1))->capture_default_str();
  sub.add_option("--seed", o.seed, "search and world seed")->capture_default_str();
  sub.add_option("--evaluations", o.evaluations, "simulated walks to try (the defaults included)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub.add_option("--seconds", o.measure_s, "measured simulated seconds per walk (after 1 s warm-up)")
      ->check(CLI::Range(1.0, 8.0))
      ->capture_default_str();
  sub.add_option("--sigma", o.sigma, "initial step, fraction of each parameter's range")
      ->check(CLI::Range(0.001, 0.5))
      ->capture_default_str();
  sub.add_option("--out", o.out, "write the best as a walk profile YAML (team config: walk.profile: FILE)");
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report, false);
}

int run_walk_optimise(WalkOptimiseOptions o) {
  auto configs = load_command_configs("walk-optimise", o.config_dir);
  if (!configs) return cli::fail(configs.status());
  eval::WalkEvalSetup setup;
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.seed = o.seed;
  setup.measure_s = o.measure_s;
  eval::WalkOptimiseSpec spec;
  spec.walk_type = o.walk_type == 0 ? WalkType::kFastTrot : WalkType::kTrot;
  eval::EsSettings es;
  es.evaluations = o.evaluations;
  es.sigma0 = o.sigma;
  es.seed = o.seed;

  const auto progress = [&](int done, double best) {
    if (done % 10 == 0 || done == o.evaluations) {
      std::fprintf(stderr, "walk-optimise: [%d/%d] best %.0f cm/min\n", done, o.evaluations, -best);
    }
  };
  const eval::WalkOptimiseResult r = eval::optimise_walk(setup, spec, es, progress);
  if (!r.seed_defaults.feasible) {
    return cli::fail("walk-optimise: the walk type's defaults break a constraint (" + r.seed_defaults.violation +
                     "); nothing to start from");
  }
  const double speedup = r.best.trial.forward_cm_per_min / r.seed_defaults.trial.forward_cm_per_min;
  std::printf("walk-optimise: walk type %d, stride %.0f cm, %d evaluations (%d feasible), seed %llu, %.0f s each\n",
              o.walk_type, spec.forward_cm, r.search.evaluations, r.search.feasible,
              static_cast<unsigned long long>(o.seed), o.measure_s);
  print_candidate("seed defaults", r.seed_defaults);
  print_candidate("best", r.best);
  std::printf("best / seed defaults: %.3f\n", speedup);

  if (!o.out.empty()) {
    WalkProfile profile;
    profile.walk_type = spec.walk_type;
    profile.pg = r.best.params.pg;
    profile.hf_mm = r.best.params.hf_mm;
    profile.hb_mm = r.best.params.hb_mm;
    profile.hdf_mm = r.best.params.hdf_mm;
    profile.hdb_mm = r.best.params.hdb_mm;
    profile.ffo_mm = r.best.params.ffo_mm;
    profile.fso_mm = r.best.params.fso_mm;
    profile.bfo_mm = r.best.params.bfo_mm;
    profile.bso_mm = r.best.params.bso_mm;
    profile.max_forward_m_per_step = spec.forward_cm / 100.0;
    std::fprintf(stderr, "walk-optimise: fitting the odometry calibration of the best stance\n");
    const eval::CalibrationFit fit = eval::fit_calibration(setup, r.best.params);
    if (!fit.error.empty()) return cli::fail("walk-optimise: calibration of the best stance: " + fit.error, cli::kExitFailed);
    profile.odometry = fit.calibration;
    char comment[512];
    std::snprintf(comment, sizeof comment,
                  "Walk profile found by `legged walk-optimise --walk-type %d --seed %llu --evaluations %d\n"
                  "--seconds %.0f`: %.0f cm/min forward in simulation against %.0f cm/min for the appendix\n"
                  "defaults (x%.3f). Use it from a team config with walk.profile (docs/locomotion.md).",
                  o.walk_type, static_cast<unsigned long long>(o.seed), o.evaluations, o.measure_s,
                  r.best.trial.forward_cm_per_min, r.seed_defaults.trial.forward_cm_per_min, speedup);
    std::ofstream file(o.out);
    file << walk_profile_yaml(profile, comment);
    if (!file) return cli::fail("walk-optimise: --out: cannot write '" + o.out + "'", cli::kExitFailed);
    std::printf("walk profile written: %s\n", o.out.c_str());
  }

  nlohmann::json improvements = nlohmann::json::array();
  for (const eval::EsStep& s : r.search.improvements) {
    improvements.push_back({{"evaluation", s.evaluation}, {"forward_cm_per_min", -s.value}});
  }
  nlohmann::json j{{"walk_type", o.walk_type},
                   {"seed", o.seed},
                   {"evaluations", r.search.evaluations},
                   {"feasible", r.search.feasible},
                   {"measure_s", o.measure_s},
                   {"max_clamped_fraction", r.max_clamped_fraction},
                   {"seed_defaults",
                    {{"forward_cm_per_min", r.seed_defaults.trial.forward_cm_per_min},
                     {"params", params_json(r.seed_defaults.params)}}},
                   {"best",
                    {{"forward_cm_per_min", r.best.trial.forward_cm_per_min},
                     {"left_cm_per_min", r.best.trial.left_cm_per_min},
                     {"turn_deg_per_s", r.best.trial.turn_deg_per_s},
                     {"params", params_json(r.best.params)}}},
                   {"speedup", speedup},
                   {"improvements", improvements},
                   {"profile", o.out.empty() ? nlohmann::json() : nlohmann::json(o.out)}};
  return finish_report(TargetSheet{}, std::move(j), o.report);
}

}  // namespace legged::launch
