// The localisation evaluation harness behind `legged loc-eval`: scripted
// runs in the simulated world with ground truth, set pieces on the lockstep
// engine (engine/session.h): the robots' whole brains, their frames and
// commands through the wire's values, as in a match.
//
// REQUIRES: a LocEvalSetup (field, robot model, the team config whose walk
//           the robots use, camera mode, seed) and, per run, a localisation
//           method and a ScenarioSpec.
// PROVIDES: ScenarioResult: position error (mean, 95th percentile, cm),
//           ball belief error (cm, where a ball is believed),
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
//   chase: red players 1..3 run the full RobotBrain (the team's behaviour)
//     and chase the ball from the kick-off; a ball that enters a goal is put
//     back on the centre spot. Errors pool the three robots. With
//     ScenarioSpec::chase_glance_every_s > 0 the harness scripts the seed
//     players' landmark glance: every glance_every_s (robots staggered) the
//     head is turned, for chase_glance_s, level to one side and then the
//     other (+-0.8 of the pan range): a behaviour around the team's
//     overrides its walk command's head (the brain's motion stage then
//     turns it, the world reads it back through the joint sensors); the
//     team's behaviour owns the head otherwise.
// Every scenario starts with set_ticks SET ticks at the kick-off placement
// (the world model resets there), then PLAYING.
// The scripted robot is a RobotBrain whose behaviour is the script (the
// walk and the head scan); its perception, world model (the localiser
// under test) and motion stage are the brain's. Motion path: the team's
// walk.motion, as the robots run it. PWalk (the default): odometry is
// PWalk's (calibrated), and the world (legs on) moves the body by the leg
// frames. thin: the commanded-speed odometry in a world with legs off.
// Camera: blobs (BlobCamera) or image (the ImageCamera's frames through the
// robots' vision with LocEvalSetup::colour_table).
// Trace (ScenarioSpec::trace): one TraceRow per evaluated robot and PLAYING
// tick: truth, belief, what was seen (the brain's RobotTrace), and which
// update the localiser made (seed method) or whether it reset particles
// (MCL): RobotTrace::localiser_update.
// Pure and deterministic: the same setup, method and spec give the same
// result.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/robot_model.h"
#include "robot/core/team_config.h"
#include "common/core/geometry.h"
#include "common/field/field_model.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/vision/colour_table.h"
#include "worldsim/camera/camera_mode.h"

namespace legged::eval {

// How robots see: the world's camera modes (worldsim/camera/camera_mode.h):
// synthesised blobs, or the rendered image run through the onboard vision.
using CameraMode = worldsim::CameraMode;
using worldsim::camera_mode_name;

enum class ScenarioKind { kFigureEight, kKidnap, kBlocked, kChase };
const char* scenario_name(ScenarioKind s);
std::optional<ScenarioKind> parse_scenario(const std::string& name);

struct ScenarioSpec {
  ScenarioKind kind = ScenarioKind::kFigureEight;
  double duration_s = 60.0;   // PLAYING time
  double kidnap_at_s = 12.0;  // kidnap only, from the start of PLAYING
  int set_ticks = 10;
  // Chase only: the scripted landmark glance (see above); 0 = never.
  double chase_glance_every_s = 4.0;
  double chase_glance_s = 1.0;
  bool trace = false;  // fill ScenarioResult::trace
};
// The scenario at its default length (figure_eight 60 s, kidnap 30 s,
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
  robot::RobotDistanceFit robot_distance;  // the robots' loaded curve (robot_distance_file.h)
  TeamConfig team;  // walk and step period; its localisation.method is overridden per run
  CameraMode camera = CameraMode::kBlobs;
  // Image mode: the robots' colour table (robot/vision/default_colour_table.h
  // loads the build's); required there.
  std::shared_ptr<const robot::vision::ColourTable> colour_table;
  uint64_t seed = 1;
};

// One robot's tick in a traced run.
struct TraceRow {
  double t_s = 0.0;  // since PLAYING began
  int robot_wire = 0;
  Pose2D truth;  // field frame
  Pose2D belief;
  double confidence = 0.0;
  int beacons_seen = 0;
  bool goal_seen = false;
  bool ball_seen = false;
  double error_m = 0.0;
  // Of the beacons seen, the largest measurement errors against truth
  // (measured - true; 0 when none seen): how good the percepts were.
  double beacon_distance_error_m = 0.0;
  double beacon_bearing_error_rad = 0.0;
  // Scripted runs: seed method none|triangulation|single_beacon|goal_heading;
  // MCL reset (sensor resetting replaced particles this frame)|none; else "".
  std::string update;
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
  // The ball belief (field point) against the true ball, over the PLAYING
  // ticks where the belief knows a ball (ball_samples of them).
  int ball_samples = 0;
  double ball_mean_cm = 0.0;
  double ball_p95_cm = 0.0;
  std::vector<TraceRow> trace;  // ScenarioSpec::trace only
  // Non-empty: the engine refused a frame or command (its parts disagree)
  // and the run stopped there; the figures are not valid.
  std::string error;
};

// Runs one scenario. Image mode without a colour table is a precondition
// failure of the caller (the command loads one): the robots see nothing.
ScenarioResult run_scenario(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec);

// The first index i >= from with ok[i..i+hold) all true (and i + hold <= size), or nullopt.
std::optional<size_t> first_stable(const std::vector<bool>& ok, size_t from, size_t hold);

}  // namespace legged::eval
