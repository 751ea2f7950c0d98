// `legged walk-eval` (contract in walk_eval_command.h).
#include "launch/eval/walk_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "launch/eval/target_sheet.h"
#include "launch/eval/walk_calibration.h"
#include "launch/eval/walk_eval.h"

namespace legged::launch {

namespace {

constexpr double kTolerance = 0.15;
struct SpeedTarget {
  const char* trial;
  const char* key;
  double cm_per_min;
};
constexpr SpeedTarget kTargets[] = {
    {"fast_trot_forward", "fast_trot_forward_cm_per_min", 1200.0},
    {"trot_forward", "trot_forward_cm_per_min", 850.0},
};

const char* calibration_key(WalkType walk_type) { return walk_type_name(walk_type); }

}  // namespace

void add_walk_eval_options(CLI::App& sub, WalkEvalOptions& o) {
  sub.description(
      "evaluate PWalk with bodies moved by their legs: each walk type (fast trot, trot) with its table\n"
      "defaults walks forward (full stride), sideways and turns on the spot on an empty field; reports\n"
      "speeds from ground truth and PWalk's odometry error (% of distance, degrees per turn), against\n"
      "the seed's speeds (fast trot ~1200 cm/min, trot ~850 cm/min, within 15 %)");
  sub.add_option("--seed", o.seed, "world seed (random slip)")->capture_default_str();
  sub.add_option("--seconds", o.measure_s, "measured simulated time per trial (after 1 s warm-up)")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  sub.add_option("--motor-dps", o.motor_dps, "leg motor speed limit, deg/s (default: PhysicsDef's)");
  sub.add_option("--slip", o.slip, "mean fraction of stride lost, 0..1 (default: PhysicsDef's)");
  sub.add_option("--ground-mm", o.ground_mm, "ground contact tolerance, mm (default: PhysicsDef's)");
  sub.add_flag("--no-noise", o.no_noise, "turn the random walk slip off");
  sub.add_flag("--no-calibration", o.no_calibration,
               "PWalk's odometry without robot.yaml's odometry_calibration (commanded = achieved)");
  sub.add_flag("--fit-calibration", o.fit_calibration,
               "also sweep commanded steps per walk type and axis and fit the calibration equations\n"
               "(achieved = gain x commanded + offset), printed as robot.yaml's odometry_calibration");
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report);
}

int run_walk_eval(WalkEvalOptions o) {
  if (o.slip > 1.0) return cli::fail("walk-eval: --slip: " + std::to_string(o.slip) + " is above 1");
  auto configs = load_command_configs("walk-eval", o.config_dir);
  if (!configs) return cli::fail(configs.status());
  eval::WalkEvalSetup setup;
  setup.field = configs->field;
  setup.robot = configs->robot;
  setup.seed = o.seed;
  setup.measure_s = o.measure_s;
  if (o.motor_dps >= 0.0) setup.physics.leg_joint_max_speed_dps = o.motor_dps;
  if (o.slip >= 0.0) setup.physics.leg_slip_fraction = o.slip;
  if (o.ground_mm >= 0.0) setup.physics.leg_ground_tolerance_mm = o.ground_mm;
  if (o.no_noise) setup.physics.walk_speed_noise_fraction = setup.physics.walk_turn_noise_fraction = 0.0;
  if (o.no_calibration) setup.robot.odometry_calibration = {};

  std::vector<eval::WalkTrialResult> results;
  const auto trials = eval::default_walk_trials();
  for (const eval::WalkTrialSpec& t : trials) {
    results.push_back(eval::run_walk_trial(setup, t));
    if (!results.back().error.empty()) return cli::fail("walk-eval: " + t.name + ": " + results.back().error, cli::kExitFailed);
    std::fprintf(stderr, "walk-eval: [%zu/%zu] %s\n", results.size(), trials.size(), t.name.c_str());
  }

  std::printf("walk-eval: legs move bodies; motor limit %.0f deg/s, slip %.3f, walk noise %.2f/%.2f, seed %llu\n",
              setup.physics.leg_joint_max_speed_dps, setup.physics.leg_slip_fraction,
              setup.physics.walk_speed_noise_fraction, setup.physics.walk_turn_noise_fraction,
              static_cast<unsigned long long>(o.seed));
  std::printf("odometry calibration: %s\n", o.no_calibration ? "none (--no-calibration)" : "robot.yaml");
  std::printf("commanded: what a perfect walk of the request gives (cm/min; deg/s for the turns)\n");
  std::printf("%-20s %4s %10s %10s %9s %10s %10s %10s %8s\n", "trial", "PG", "fwd_cm/min", "left_cm/min", "turn_d/s",
              "commanded", "odo_err_%", "odo_deg/turn", "clamped");
  for (const auto& r : results) {
    const double cmd = r.commanded_forward_cm_per_min != 0.0 ? r.commanded_forward_cm_per_min
                                                             : (r.commanded_left_cm_per_min != 0.0
                                                                    ? r.commanded_left_cm_per_min
                                                                    : r.commanded_turn_deg_per_s);
    std::printf("%-20s %4d %10.0f %10.0f %9.1f %10.1f %10.1f %10.1f %8d\n", r.name.c_str(), r.pg,
                r.forward_cm_per_min, r.left_cm_per_min, r.turn_deg_per_s, cmd, r.odometry_position_error_pct,
                r.odometry_heading_error_deg_per_turn, r.clamped_frames);
  }
  TargetSheet targets;
  for (const SpeedTarget& t : kTargets) {
    for (const auto& r : results) {
      if (r.name != t.trial) continue;
      targets.add({t.key, r.forward_cm_per_min, TargetBound::kWithin, t.cm_per_min, kTolerance,
                   TargetUnit::kCmPerMinute, ""});
    }
  }
  targets.print(stdout);
  nlohmann::json fitted = nlohmann::json::object();
  if (o.fit_calibration) {
    std::printf("fitted odometry calibration (achieved = gain x commanded + offset, per step), for robot.yaml:\n");
    std::printf("odometry_calibration:\n");
    for (WalkType type : {WalkType::kFastTrot, WalkType::kTrot}) {
      const eval::CalibrationFit fit = eval::fit_calibration(setup, robot::pwalk::default_params(type));
      if (!fit.error.empty()) return cli::fail("walk-eval: calibration sweep: " + fit.error, cli::kExitFailed);
      std::fprintf(stderr, "walk-eval: calibration sweep of the %s done\n", walk_type_name(type));
      const OdometryCalibration& c = fit.calibration;
      std::printf("  %s:\n    forward_gain: %.3f\n    forward_offset_cm: %.3f\n    left_gain: %.3f\n"
                  "    left_offset_cm: %.3f\n    turn_gain: %.3f\n    turn_offset_deg: %.3f\n",
                  calibration_key(type), c.forward_gain, c.forward_offset_cm, c.left_gain, c.left_offset_cm,
                  c.turn_gain, c.turn_offset_deg);
      nlohmann::json points = nlohmann::json::array();
      for (const eval::CalibrationPoint& p : fit.points) {
        points.push_back({{"axis", std::string(1, p.axis)}, {"commanded", p.commanded}, {"achieved", p.achieved}});
      }
      fitted[calibration_key(type)] = {{"forward_gain", c.forward_gain},   {"forward_offset_cm", c.forward_offset_cm},
                                       {"left_gain", c.left_gain},         {"left_offset_cm", c.left_offset_cm},
                                       {"turn_gain", c.turn_gain},         {"turn_offset_deg", c.turn_offset_deg},
                                       {"points", points}};
    }
  }
  nlohmann::json j;
  if (o.fit_calibration) j["fitted_calibration"] = fitted;
  nlohmann::json used = nlohmann::json::object();
  for (WalkType type : {WalkType::kFastTrot, WalkType::kTrot}) {
    const OdometryCalibration& c = setup.robot.odometry_calibration[gait_index(type)];
    used[calibration_key(type)] = {{"forward_gain", c.forward_gain}, {"forward_offset_cm", c.forward_offset_cm},
                                   {"left_gain", c.left_gain},       {"left_offset_cm", c.left_offset_cm},
                                   {"turn_gain", c.turn_gain},       {"turn_offset_deg", c.turn_offset_deg}};
  }
  j["odometry_calibration"] = used;
  j["seed"] = o.seed;
  j["measure_s"] = setup.measure_s;
  j["physics"] = {{"legs_move_bodies", true},
                  {"leg_joint_max_speed_dps", setup.physics.leg_joint_max_speed_dps},
                  {"leg_slip_fraction", setup.physics.leg_slip_fraction},
                  {"leg_ground_tolerance_mm", setup.physics.leg_ground_tolerance_mm},
                  {"walk_speed_noise_fraction", setup.physics.walk_speed_noise_fraction},
                  {"walk_turn_noise_fraction", setup.physics.walk_turn_noise_fraction}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : results) {
    list.push_back({{"name", r.name},
                    {"walk_type", walk_type_octet(r.walk_type)},
                    {"pg", r.pg},
                    {"commanded_forward_cm_per_min", r.commanded_forward_cm_per_min},
                    {"commanded_left_cm_per_min", r.commanded_left_cm_per_min},
                    {"commanded_turn_deg_per_s", r.commanded_turn_deg_per_s},
                    {"forward_cm_per_min", r.forward_cm_per_min},
                    {"left_cm_per_min", r.left_cm_per_min},
                    {"turn_deg_per_s", r.turn_deg_per_s},
                    {"distance_m", r.distance_m},
                    {"turned_deg", r.turned_deg},
                    {"odometry_position_error_m", r.odometry_position_error_m},
                    {"odometry_position_error_pct", r.odometry_position_error_pct},
                    {"odometry_heading_error_deg", r.odometry_heading_error_deg},
                    {"odometry_heading_error_deg_per_turn", r.odometry_heading_error_deg_per_turn},
                    {"clamped_frames", r.clamped_frames}});
  }
  j["results"] = list;
  return finish_report(targets, std::move(j), o.report);
}

}  // namespace legged::launch
