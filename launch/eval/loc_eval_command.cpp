// `legged loc-eval` (contract in loc_eval_command.h).
#include "launch/eval/loc_eval_command.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "launch/eval/loc_eval.h"
#include "launch/eval/target_sheet.h"
#include "robot/vision/default_colour_table.h"

namespace legged::launch {

namespace {

using eval::ScenarioKind;
using eval::ScenarioResult;

constexpr double kSeedMeanLimitCm = 15.0;
constexpr double kMclMeanLimitCm = 10.0;
constexpr double kMclKidnapLimitS = 5.0;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Pooled (by samples) mean over the non-kidnap runs of one method.
bool pooled_mean(const std::vector<ScenarioResult>& results, LocalisationMethod m, double* mean_cm,
                 std::vector<std::string>* scenarios) {
  double sum = 0.0;
  int n = 0;
  for (const ScenarioResult& r : results) {
    if (r.method != m || r.scenario == ScenarioKind::kKidnap) continue;
    sum += r.mean_cm * r.samples;
    n += r.samples;
    scenarios->push_back(eval::scenario_name(r.scenario));
  }
  if (n == 0) return false;
  *mean_cm = sum / n;
  return true;
}

}  // namespace

void add_loc_eval_options(CLI::App& sub, LocEvalOptions& o) {
  sub.description(
      "evaluate localisation against worldsim ground truth: figure_eight (60 s, head scanning), kidnap\n"
      "(picked up and put at the mirror point), blocked (walking into walls), chase (three robots\n"
      "with full brains chasing the ball); per localiser the position error (mean, p95, cm), the\n"
      "heading error (degrees) and the time to recover after the kidnap (s)");
  sub.add_option("--localiser", o.localiser, "seed, mcl, dead_reckoning (baseline) or all")
      ->check(CLI::IsMember({"seed", "mcl", "dead_reckoning", "all"}))
      ->capture_default_str();
  sub.add_option("--scenario", o.scenario, "figure_eight, kidnap, blocked, chase or all")
      ->check(CLI::IsMember({"figure_eight", "kidnap", "blocked", "chase", "all"}))
      ->capture_default_str();
  sub.add_option("--seed", o.seed, "world seed (walk slip) and robots' seed: same seed, same figures")
      ->capture_default_str();
  sub.add_option("--camera", o.camera,
                 "camera mode: blobs (synthesised blobs) or image (rendered image through the onboard vision)")
      ->capture_default_str();
  sub.add_option("--seed-improvements", o.seed_improvements,
                 "seed method: on (the improvements beyond the report), off (the report's rules only) or config\n"
                 "(the team's localisation.seed_improvements)")
      ->check(CLI::IsMember({"on", "off", "config"}))
      ->capture_default_str();
  sub.add_option("--chase-glance-every", o.chase_glance_every_s,
                 "chase: seconds between the scripted landmark glances of each robot (0: the behaviour's head only)")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  sub.add_option("--colour-table", o.colour_table, "image mode: the colour table (default: the build's)");
  sub.add_option("--trace", o.trace_path,
                 "write a CSV with one row per robot and PLAYING tick (truth, belief, what was seen, update)");
  sub.add_option("--team", o.team, "team config whose walk the robots use")->capture_default_str();
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report);
}

int run_loc_eval(LocEvalOptions o) {
  eval::LocEvalSetup setup;
  const std::optional<worldsim::CameraMode> camera = worldsim::parse_camera_mode(o.camera);
  if (!camera) return cli::fail("loc-eval: --camera: unknown mode '" + o.camera + "' (image or blobs)");
  setup.camera = *camera;
  if (setup.camera == eval::CameraMode::kImage) {
    auto table = robot::vision::load_colour_table(o.colour_table.empty() ? robot::vision::default_colour_table_path()
                                                                        : o.colour_table);
    if (!table) return cli::fail("loc-eval: --colour-table: " + table.status().message());
    setup.colour_table = *table;
  }
  std::ofstream trace;
  if (!o.trace_path.empty()) {
    trace.open(o.trace_path);
    if (!trace) return cli::fail("loc-eval: --trace: cannot write '" + o.trace_path + "'");
    trace << "scenario,localiser,robot,t_s,truth_x_m,truth_y_m,truth_h_rad,belief_x_m,belief_y_m,belief_h_rad,"
             "confidence,error_m,beacons_seen,goal_seen,ball_seen,beacon_distance_error_m,beacon_bearing_error_rad,"
             "update\n";
  }
  auto configs = load_command_configs("loc-eval", o.config_dir, {{"--team", o.team}});
  if (!configs) return cli::fail(configs.status());
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.robot_distance = configs->robot_distance;
  setup.team = configs->teams[0];
  if (o.seed_improvements != "config") setup.team.localisation.seed_improvements = o.seed_improvements == "on";
  setup.seed = o.seed;

  std::vector<LocalisationMethod> methods;
  if (o.localiser == "all") {
    methods = {LocalisationMethod::kSeed, LocalisationMethod::kMcl, LocalisationMethod::kDeadReckoning};
  } else {
    LocalisationMethod m;
    if (!parse_localisation_method(o.localiser, &m))
      return cli::fail("loc-eval: --localiser: unknown '" + o.localiser + "'");
    methods = {m};
  }
  std::vector<ScenarioKind> scenarios;
  if (o.scenario == "all") {
    scenarios = {ScenarioKind::kFigureEight, ScenarioKind::kKidnap, ScenarioKind::kBlocked, ScenarioKind::kChase};
  } else if (auto k = eval::parse_scenario(o.scenario)) {
    scenarios = {*k};
  } else {
    return cli::fail("loc-eval: --scenario: unknown '" + o.scenario + "'");
  }

  std::vector<ScenarioResult> results;
  const size_t runs = methods.size() * scenarios.size();
  const auto start = std::chrono::steady_clock::now();
  for (ScenarioKind k : scenarios) {
    for (LocalisationMethod m : methods) {
      const auto t0 = std::chrono::steady_clock::now();
      eval::ScenarioSpec spec = eval::default_spec(k);
      spec.trace = trace.is_open();
      spec.chase_glance_every_s = o.chase_glance_every_s;
      results.push_back(eval::run_scenario(setup, m, spec));
      if (!results.back().error.empty()) {
        return cli::fail(std::string("loc-eval: ") + eval::scenario_name(k) + ": " + results.back().error,
                         cli::kExitFailed);
      }
      for (const eval::TraceRow& row : results.back().trace) {
        char line[320];
        std::snprintf(line, sizeof line,
                      "%s,%s,%d,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.0f,%.4f,%d,%d,%d,%.4f,%.4f,%s\n",
                      eval::scenario_name(k), localisation_method_name(m), row.robot_wire, row.t_s, row.truth.x_m,
                      row.truth.y_m, row.truth.heading_rad, row.belief.x_m, row.belief.y_m, row.belief.heading_rad,
                      row.confidence, row.error_m, row.beacons_seen, row.goal_seen ? 1 : 0, row.ball_seen ? 1 : 0,
                      row.beacon_distance_error_m, row.beacon_bearing_error_rad, row.update.c_str());
        trace << line;
      }
      results.back().trace.clear();
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "loc-eval: [%zu/%zu] %s %s: %.1f s\n", results.size(), runs, localisation_method_name(m),
                   eval::scenario_name(k), took);
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("loc-eval: camera mode %s, seed %llu, team walk %s (motion %s), seed method %s\n",
              eval::camera_mode_name(setup.camera), static_cast<unsigned long long>(o.seed), o.team.c_str(),
              walk_motion_name(setup.team.walk.motion),
              setup.team.localisation.seed_improvements ? "with improvements" : "report rules only");
  std::printf("%-14s %-15s %8s %8s %8s %9s %9s %11s %8s %8s\n", "scenario", "localiser", "mean_cm", "p95_cm", "max_cm",
              "head_deg", "head_p95", "recovery_s", "ball_cm", "ball_p95");
  for (const ScenarioResult& r : results) {
    std::string recovery = "-";
    if (r.scenario == ScenarioKind::kKidnap) recovery = r.kidnap_recovery_s ? fmt(*r.kidnap_recovery_s) : "never";
    std::printf("%-14s %-15s %8.1f %8.1f %8.1f %9.1f %9.1f %11s %8.1f %8.1f\n", eval::scenario_name(r.scenario),
                localisation_method_name(r.method), r.mean_cm, r.p95_cm, r.max_cm, r.heading_mean_deg,
                r.heading_p95_deg, recovery.c_str(), r.ball_mean_cm, r.ball_p95_cm);
  }

  // The targets are stated for the image camera; other modes only report.
  TargetSheet targets;
  if (setup.camera == eval::CameraMode::kImage) {
    auto mean_target = [&](LocalisationMethod m, double limit, const char* key) {
      double mean = 0.0;
      std::vector<std::string> used;
      if (!pooled_mean(results, m, &mean, &used)) return;
      targets.add({key, mean, TargetBound::kBelow, limit, 0.0, TargetUnit::kCentimetres,
                   "pooled over " + std::to_string(used.size()) + " runs"});
    };
    mean_target(LocalisationMethod::kSeed, kSeedMeanLimitCm, "seed_mean_cm");
    mean_target(LocalisationMethod::kMcl, kMclMeanLimitCm, "mcl_mean_cm");
    for (const ScenarioResult& r : results) {
      if (r.method != LocalisationMethod::kMcl || r.scenario != ScenarioKind::kKidnap) continue;
      targets.add({"mcl_kidnap_recovery_s", r.kidnap_recovery_s, TargetBound::kBelow, kMclKidnapLimitS, 0.0,
                   TargetUnit::kSeconds, r.kidnap_recovery_s ? "" : "never recovered"});
    }
  }
  targets.print(stdout, std::string("the targets are stated for the image camera; this run is ") +
                            eval::camera_mode_name(setup.camera) + " mode");
  std::fprintf(stderr, "loc-eval: %zu runs in %.1f s\n", runs, total_s);

  nlohmann::json j;
  j["camera"] = eval::camera_mode_name(setup.camera);
  j["seed"] = o.seed;
  j["team_walk"] = o.team;
  j["motion"] = walk_motion_name(setup.team.walk.motion);
  j["seed_improvements"] = setup.team.localisation.seed_improvements;
  nlohmann::json list = nlohmann::json::array();
  for (const ScenarioResult& r : results) {
    nlohmann::json e = {{"localiser", localisation_method_name(r.method)},
                        {"scenario", eval::scenario_name(r.scenario)},
                        {"samples", r.samples},
                        {"mean_cm", r.mean_cm},
                        {"p95_cm", r.p95_cm},
                        {"max_cm", r.max_cm},
                        {"heading_mean_deg", r.heading_mean_deg},
                        {"heading_p95_deg", r.heading_p95_deg},
                        {"ball_samples", r.ball_samples},
                        {"ball_mean_cm", r.ball_mean_cm},
                        {"ball_p95_cm", r.ball_p95_cm}};
    if (r.scenario == ScenarioKind::kKidnap) {
      e["kidnap_recovery_s"] = r.kidnap_recovery_s ? nlohmann::json(*r.kidnap_recovery_s) : nlohmann::json(nullptr);
    }
    list.push_back(e);
  }
  j["results"] = list;
  std::fflush(stdout);
  return finish_report(targets, std::move(j), o.report);
}

}  // namespace legged::launch
