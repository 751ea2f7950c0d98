// The localisation evaluation harness behind `legged loc-eval`: scripted
// runs in the simulated world with ground truth, one process (DESIGN
// section 3 allows the pure cores to be hosted together for evaluation).
//
// REQUIRES: a LocEvalSetup (field, robot model, the team config whose walk
//           the robots use, camera mode, seed) and, per run, a localisation
//           method and a ScenarioSpec.
// PROVIDES: ScenarioResult: position error (mean, 95th percentile, cm),
//           heading error (mean, 95th percentile, degrees) over every
//           PLAYING tick of the robot(s) evaluated, and for the kidnap the
//           time until the belief is back (kRecovered*).
// Scenarios (robot blue-2 unless noted; the world's walk slip applies):
//   figure_eight: turn 90 degrees on the spot, then a figure-eight of two
//     0.55 m circles at 0.18 m/s, the head panning +-0.8 of its range with
//     a 4 s triangle wave (tilt 0, beacons in view).
//   kidnap: the figure-eight; at kidnap_at_s the robot is picked up and put
//     at the point mirror of where it is (x, y, heading + pi) without the
//     robot being told.
//   blocked: walk at full speed into the side wall, push on, turn round,
//     walk into the other side wall, repeat: odometry says it moves while
//     the wall holds it.
//   chase: red players 1..3 run the full RobotBrain (simple behaviour) and
//     chase the ball from the kick-off; a ball that enters a goal is put
//     back on the centre spot. Errors pool the three robots.
// Every scenario starts with set_ticks SET ticks at the kick-off placement
// (the world model resets there), then PLAYING. The scripted scenarios use
// the brain's world model class directly (make_world_model) fed by
// perceive(), with the walk turned into odometry and body motion by
// run_motion exactly as in the brain.
// Pure and deterministic: the same setup, method and spec give the same
// result.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "common/config/team_config.h"
#include "common/field/field_model.h"

namespace legged::eval {

// How robots see: synthesised blobs now; the image camera (worldsim image
// rendering + robot/vision) comes with the vision issue.
enum class CameraMode { kBlobs, kImage };
const char* camera_mode_name(CameraMode m);

enum class ScenarioKind { kFigureEight, kKidnap, kBlocked, kChase };
const char* scenario_name(ScenarioKind s);
std::optional<ScenarioKind> parse_scenario(const std::string& name);

struct ScenarioSpec {
  ScenarioKind kind = ScenarioKind::kFigureEight;
  double duration_s = 60.0;   // PLAYING time
  double kidnap_at_s = 12.0;  // kidnap only, from the start of PLAYING
  int set_ticks = 10;
};
// The scenario as the issue asks for it (figure_eight 60 s, kidnap 30 s,
// blocked 40 s, chase 40 s).
ScenarioSpec default_spec(ScenarioKind kind);

// Recovered after a kidnap: position error below this and heading error
// below that, staying so for kRecoveredHoldS.
constexpr double kRecoveredPositionM = 0.25;
constexpr double kRecoveredHeadingRad = 20.0 * 3.14159265358979323846 / 180.0;
constexpr double kRecoveredHoldS = 1.0;

struct LocEvalSetup {
  FieldModel field;
  RobotModel robot;
  TeamConfig team;  // walk and step period; its localisation.method is overridden per run
  CameraMode camera = CameraMode::kBlobs;
  uint64_t seed = 1;
};

struct ScenarioResult {
  LocalisationMethod method = LocalisationMethod::kSeed;
  ScenarioKind scenario = ScenarioKind::kFigureEight;
  int samples = 0;
  double mean_cm = 0.0;
  double p95_cm = 0.0;
  double max_cm = 0.0;
  double heading_mean_deg = 0.0;
  double heading_p95_deg = 0.0;
  // Kidnap only: seconds from the kidnap to recovery; nullopt if the belief
  // never recovered before the run ended.
  std::optional<double> kidnap_recovery_s;
};

// Runs one scenario. An unsupported camera mode is a precondition failure
// of the caller (the command checks it): it runs in blob mode.
ScenarioResult run_scenario(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec);

// Statistics helpers (exposed for tests).
double mean_of(const std::vector<double>& v);
double percentile_of(std::vector<double> v, double p);  // nearest rank, p in [0, 1]
// The first index i >= from with ok[i..i+hold) all true (and i + hold <= size), or nullopt.
std::optional<size_t> first_stable(const std::vector<bool>& ok, size_t from, size_t hold);

}  // namespace legged::eval
