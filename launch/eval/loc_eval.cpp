// The loc-eval harness (contract in loc_eval.h).
#include "launch/eval/loc_eval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "common/core/geometry.h"
#include "common/core/statistics.h"
#include "common/field/kickoff.h"
#include "launch/sim/brain_world_bridge.h"
#include "robot/core/robot_brain.h"
#include "robot/localisation/localised_world_model.h"
#include "robot/localisation/mcl/mcl_localiser.h"
#include "robot/localisation/seed/seed_localiser.h"
#include "robot/motion/motion.h"
#include "robot/motion/pwalk_motion.h"
#include "robot/perception/perceive.h"
#include "robot/vision/frame_vision.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/world_scene.h"
#include "worldsim/physics/world.h"
#include "worldsim/sensors/robot_sensors.h"

namespace legged::eval {

namespace {

using robot::JointAngles;
using robot::Odometry;
using robot::WalkCommand;


// Scripted motion as body rates (m/s, rad/s); the head is scripted apart.
struct Rates {
  double forward_mps = 0.0;
  double turn_radps = 0.0;
};

constexpr double kEightRadiusM = 0.55;
constexpr double kEightSpeedMps = 0.18;
constexpr double kTurnRateRadps = kPi / 3.0;  // 90 degrees in 1.5 s
constexpr double kInitialTurnS = 1.5;

Rates figure_eight_rates(double t_s) {
  if (t_s < kInitialTurnS) return {0.0, kTurnRateRadps};
  const double loop_s = 2.0 * kPi * kEightRadiusM / kEightSpeedMps;
  const int loop = static_cast<int>(std::floor((t_s - kInitialTurnS) / loop_s));
  const double omega = kEightSpeedMps / kEightRadiusM;
  return {kEightSpeedMps, loop % 2 == 0 ? -omega : omega};
}

// Into one side wall, push, turn round, into the other, and so on.
Rates blocked_rates(double t_s, double max_forward_mps) {
  if (t_s < kInitialTurnS) return {0.0, kTurnRateRadps};
  t_s -= kInitialTurnS;
  const double first_walk_s = 8.0, walk_s = 12.0, turn_s = 3.0;  // 3 s at pi/3 rad/s: half a turn
  if (t_s < first_walk_s) return {max_forward_mps, 0.0};
  t_s = std::fmod(t_s - first_walk_s, turn_s + walk_s);
  if (t_s < turn_s) return {0.0, kTurnRateRadps};
  return {max_forward_mps, 0.0};
}

// The head scan: pan a 4 s triangle wave over +-0.8 of the range, level tilt.
void scan_head(double t_s, const RobotModel& model, WalkCommand* cmd) {
  const double period_s = 4.0;
  const double phase = std::fmod(t_s, period_s) / period_s;
  const double sweep = 1.0 - 4.0 * std::abs(phase - 0.5);  // -1..1
  cmd->head_type = robot::HeadType::kAbsolute;
  cmd->head_pan_rad = 0.8 * sweep * model.head.pan_max_rad;
  cmd->head_tilt_rad = std::clamp(0.0, model.head.tilt_min_rad, model.head.tilt_max_rad);
}

// The walk that achieves the rates: PWalk's legs achieve gain x commanded
// (robot.yaml odometry_calibration), so PWalk is asked for rate / gain and
// the path is the scripted one rather than a wider figure running into the
// walls. The thin stage's walk achieves what it is asked.
WalkCommand walk_for(const Rates& r, const TeamConfig& team, const RobotModel& model) {
  WalkCommand cmd;
  cmd.walk_type = team.walk.walk_type;
  cmd.step_period_s = team.walk.step_period_s();
  double forward_gain = 1.0, turn_gain = 1.0;
  if (team.walk.motion == WalkMotion::kPWalk && is_gait(team.walk.walk_type)) {
    const OdometryCalibration& c = model.odometry_calibration[static_cast<size_t>(gait_index(team.walk.walk_type))];
    if (c.forward_gain > 0.2) forward_gain = c.forward_gain;
    if (c.turn_gain > 0.2) turn_gain = c.turn_gain;
  }
  cmd.forward_m_per_step = r.forward_mps / forward_gain * cmd.step_period_s;
  cmd.turn_ccw_rad_per_step = r.turn_radps / turn_gain * cmd.step_period_s;
  return cmd;
}

GameState game_at(int64_t tick, int set_ticks, TeamColour kickoff) {
  GameState g;
  g.tick = tick;
  g.state = tick < set_ticks ? PlayState::kSet : PlayState::kPlaying;
  g.kickoff_team = kickoff;
  g.team(TeamColour::kRed).attacks_yellow = true;
  g.team(TeamColour::kBlue).attacks_yellow = false;
  g.team(TeamColour::kRed).name = "red";
  g.team(TeamColour::kBlue).name = "blue";
  return g;
}

struct Errors {
  std::vector<double> position_m;
  std::vector<double> heading_rad;
  void add(const Pose2D& belief, const Pose2D& truth) {
    position_m.push_back(std::hypot(belief.x_m - truth.x_m, belief.y_m - truth.y_m));
    heading_rad.push_back(std::abs(normalize_angle_rad(belief.heading_rad - truth.heading_rad)));
  }
  std::vector<double> ball_m;
  void add_ball(bool known, const Vec2& belief, const Vec2& truth) {
    if (known) ball_m.push_back((belief - truth).norm());
  }
};

ScenarioResult summarise(LocalisationMethod method, ScenarioKind kind, const Errors& e) {
  ScenarioResult r;
  r.method = method;
  r.scenario = kind;
  r.samples = static_cast<int>(e.position_m.size());
  if (e.position_m.empty()) return r;
  r.mean_cm = 100.0 * mean(e.position_m).value_or(0.0);
  r.p95_cm = 100.0 * percentile_nearest_rank(e.position_m, 0.95).value_or(0.0);
  r.max_cm = 100.0 * *std::max_element(e.position_m.begin(), e.position_m.end());
  r.heading_mean_deg = rad_to_deg(mean(e.heading_rad).value_or(0.0));
  r.heading_p95_deg = rad_to_deg(percentile_nearest_rank(e.heading_rad, 0.95).value_or(0.0));
  r.ball_samples = static_cast<int>(e.ball_m.size());
  r.ball_mean_cm = 100.0 * mean(e.ball_m).value_or(0.0);
  r.ball_p95_cm = 100.0 * percentile_nearest_rank(e.ball_m, 0.95).value_or(0.0);
  return r;
}

worldsim::WorldDef world_def(const LocEvalSetup& setup) {
  worldsim::WorldDef def;
  def.field = setup.field;
  def.robot = setup.robot;
  def.seed = setup.seed;
  return def;
}

const char* update_name(robot::localisation::SeedUpdate u) {
  switch (u) {
    case robot::localisation::SeedUpdate::kNone:
      return "none";
    case robot::localisation::SeedUpdate::kTriangulation:
      return "triangulation";
    case robot::localisation::SeedUpdate::kSingleBeacon:
      return "single_beacon";
    case robot::localisation::SeedUpdate::kGoalHeading:
      return "goal_heading";
  }
  return "none";
}

int beacons_seen(const robot::Percepts& p) {
  int n = 0;
  for (const robot::BeaconPercept& b : p.beacons) n += b.object.seen && b.beacon_index >= 0 ? 1 : 0;
  return n;
}

TraceRow trace_row(double t_s, int wire, const Pose2D& truth, const robot::WorldState& state,
                   const robot::Percepts& percepts, const FieldModel& field) {
  TraceRow row;
  row.t_s = t_s;
  row.robot_wire = wire;
  row.truth = truth;
  row.belief = state.pose;
  row.confidence = state.pose_confidence;
  row.beacons_seen = beacons_seen(percepts);
  row.goal_seen = percepts.yellow_goal.seen || percepts.blue_goal.seen;
  row.ball_seen = percepts.ball.seen;
  row.error_m = std::hypot(state.pose.x_m - truth.x_m, state.pose.y_m - truth.y_m);
  for (const robot::BeaconPercept& b : percepts.beacons) {
    if (!b.object.seen || b.beacon_index < 0 || b.beacon_index >= static_cast<int>(field.beacons().size())) continue;
    const Vec2 rel = truth.to_relative(field.beacons()[static_cast<size_t>(b.beacon_index)].position_m);
    const double d_err = b.object.position_m.norm() - rel.norm();
    const double b_err = normalize_angle_rad(b.object.position_m.angle_rad() - rel.angle_rad());
    if (std::abs(d_err) > std::abs(row.beacon_distance_error_m)) row.beacon_distance_error_m = d_err;
    if (std::abs(b_err) > std::abs(row.beacon_bearing_error_rad)) row.beacon_bearing_error_rad = b_err;
  }
  return row;
}

// The onboard vision of the scripted robot in image mode: the rendered
// image to blobs (robot/vision) to percepts, as RobotBrain does it.
class ScriptedPerception {
 public:
  explicit ScriptedPerception(const LocEvalSetup& setup) : setup_(setup) {
    if (setup.camera == CameraMode::kImage && setup.colour_table) {
      vision_ = std::make_unique<robot::vision::FrameVision>(setup.colour_table);
    }
  }
  robot::Percepts perceive(const robot::RobotInputs& in) {
    if (in.image.empty()) return robot::perceive(in.blobs, in.joints, setup_.robot, setup_.field, setup_.robot_distance);
    if (!vision_) return robot::Percepts();
    RobotModel image_model = setup_.robot;
    image_model.camera.width_px = in.image.width_px;
    image_model.camera.height_px = in.image.height_px;
    const BlobList& blobs =
        vision_->process(robot::vision::YuvImageView{in.image.yuv.data(), in.image.width_px, in.image.height_px});
    return robot::perceive(blobs, in.joints, image_model, setup_.field, setup_.robot_distance);
  }

 private:
  const LocEvalSetup& setup_;
  std::unique_ptr<robot::vision::FrameVision> vision_;
};

// The scripted robot's motion stage: the team's walk.motion.
class ScriptedMotion {
 public:
  explicit ScriptedMotion(const LocEvalSetup& setup) : setup_(setup) {
    if (setup.team.walk.motion == WalkMotion::kPWalk)
      pwalk_ = std::make_unique<robot::PWalkMotion>(setup.robot, setup.team);
  }
  bool moves_by_legs() const { return pwalk_ != nullptr; }
  // One tick: the body command for the world; *odometry gets the stage's.
  worldsim::RobotCommand step(const WalkCommand& walk, const robot::JointAngles& joints, Odometry* odometry) {
    robot::RobotOutputs out;
    out.walk = walk;
    const robot::MotionOutput motion =
        pwalk_ ? pwalk_->step(walk) : robot::run_motion(walk, joints, setup_.robot, setup_.team);
    *odometry = motion.odometry;
    out.frames = motion.frames;
    return pwalk_ ? sim::body_command(out) : sim::body_command(walk, motion.frames.back());
  }

 private:
  const LocEvalSetup& setup_;
  std::unique_ptr<robot::PWalkMotion> pwalk_;
};

// One robot (blue-2) on a scripted walk, its world model fed by perceive().
ScenarioResult run_scripted(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec) {
  const RobotId id{TeamColour::kBlue, 2};
  const int wire = id.wire();
  ScriptedMotion motion(setup);
  // PWalk moves the body by its legs (the world's default); the thin stage's
  // standing legs would not, so its walk request drives the body directly.
  worldsim::WorldDef def = world_def(setup);
  def.physics.legs_move_bodies = motion.moves_by_legs();
  worldsim::World world(def);
  const sim::SimCamera camera(setup.field, setup.robot, setup.camera);
  ScriptedPerception perception(setup);
  for (int w = 0; w < kMaxRobots; ++w) world.set_active(w, w == wire);
  const TeamColour kickoff = id.team;
  world.place_robot(wire, kickoff_pose(setup.field, id, /*attacks_yellow=*/false, /*kicking_off=*/true));
  // The ball lies in a corner, out of the scripted paths' way.
  world.place_ball({-0.8 * setup.field.half_length_m(), 0.75 * setup.field.half_width_m()});

  LocalisationDef loc_def = setup.team.localisation;
  loc_def.method = method;
  std::unique_ptr<robot::WorldModel> model = robot::make_world_model(id, setup.field, loc_def, setup.seed, kTickS);
  const auto* localised = dynamic_cast<const robot::LocalisedWorldModel*>(model.get());

  const int64_t playing_ticks = static_cast<int64_t>(std::llround(spec.duration_s / kTickS));
  const int64_t total = spec.set_ticks + playing_ticks;
  const int64_t kidnap_tick = spec.set_ticks + static_cast<int64_t>(std::llround(spec.kidnap_at_s / kTickS));
  Errors errors;
  std::vector<bool> ok;
  std::vector<TraceRow> trace;
  Odometry last_odometry;
  std::array<worldsim::RobotCommand, kMaxRobots> commands{};
  for (int64_t tick = 0; tick < total; ++tick) {
    if (spec.kind == ScenarioKind::kKidnap && tick == kidnap_tick) {
      const Pose2D p = world.robot(wire).pose;
      world.place_robot(wire, {-p.x_m, -p.y_m, normalize_angle_rad(p.heading_rad + kPi)});
    }
    const GameState game = game_at(tick, spec.set_ticks, kickoff);
    const robot::RobotInputs in = sim::robot_inputs(world, camera, worldsim::scene_of(world), wire, game);
    const robot::Percepts percepts = perception.perceive(in);
    model->update(percepts, last_odometry, game, tick);
    const double t_s = static_cast<double>(tick - spec.set_ticks) * kTickS;
    if (game.state == PlayState::kPlaying) {
      const Pose2D truth = world.robot(wire).pose;
      errors.add(model->state().pose, truth);
      errors.add_ball(model->state().ball.known, model->state().ball.field_m, world.ball().position_m);
      ok.push_back(errors.position_m.back() < kRecoveredPositionM && errors.heading_rad.back() < kRecoveredHeadingRad);
      if (spec.trace) {
        trace.push_back(trace_row(t_s, wire, truth, model->state(), percepts, setup.field));
        const auto* seed_loc =
            localised ? dynamic_cast<const robot::localisation::SeedLocaliser*>(&localised->localiser()) : nullptr;
        if (seed_loc) trace.back().update = update_name(seed_loc->last_update());
        const auto* mcl_loc =
            localised ? dynamic_cast<const robot::localisation::MclLocaliser*>(&localised->localiser()) : nullptr;
        if (mcl_loc) trace.back().update = mcl_loc->last_reset_fraction() > 0.0 ? "reset" : "none";
      }
    }

    WalkCommand walk;  // SET: stand, head level
    if (game.state == PlayState::kPlaying) {
      const Rates rates = spec.kind == ScenarioKind::kBlocked ? blocked_rates(t_s, setup.robot.walk.max_forward_mps)
                                                              : figure_eight_rates(t_s);
      walk = walk_for(rates, setup.team, setup.robot);
      scan_head(t_s, setup.robot, &walk);
    } else {
      walk = walk_for({}, setup.team, setup.robot);
    }
    commands[wire] = motion.step(walk, in.joints, &last_odometry);
    world.step(commands);
  }

  ScenarioResult r = summarise(method, spec.kind, errors);
  r.trace = std::move(trace);
  if (spec.kind == ScenarioKind::kKidnap) {
    const size_t from = static_cast<size_t>(std::max<int64_t>(0, kidnap_tick - spec.set_ticks));
    const size_t hold = static_cast<size_t>(std::llround(kRecoveredHoldS / kTickS));
    if (auto at = first_stable(ok, from, hold)) r.kidnap_recovery_s = static_cast<double>(*at - from) * kTickS;
  }
  return r;
}

// The scripted landmark glance of the chase (loc_eval.h): whether robot k
// glances at t_s, and to which side.
bool glance_head(const ScenarioSpec& spec, size_t k, double t_s, const RobotModel& model, worldsim::RobotCommand* cmd) {
  if (spec.chase_glance_every_s <= 0.0 || spec.chase_glance_s <= 0.0) return false;
  // Robots staggered over the period so they do not all look away at once.
  const double offset_s = spec.chase_glance_every_s * (0.5 + static_cast<double>(k) / kPlayersPerTeam);
  const double phase_s = std::fmod(t_s + offset_s, spec.chase_glance_every_s);
  if (phase_s >= spec.chase_glance_s) return false;
  const double side = phase_s < 0.5 * spec.chase_glance_s ? 1.0 : -1.0;
  cmd->head_pan_rad = side * 0.8 * model.head.pan_max_rad;
  cmd->head_tilt_rad = std::clamp(0.0, model.head.tilt_min_rad, model.head.tilt_max_rad);
  return true;
}

// Red players 1..3 with full brains chase the ball from the kick-off.
ScenarioResult run_chase(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec) {
  worldsim::WorldDef def = world_def(setup);
  def.physics.legs_move_bodies = setup.team.walk.motion == WalkMotion::kPWalk;
  worldsim::World world(def);
  const sim::SimCamera camera(setup.field, setup.robot, setup.camera);
  TeamConfig team = setup.team;
  team.localisation.method = method;
  std::vector<RobotId> ids;
  std::vector<std::unique_ptr<robot::RobotBrain>> brains;
  for (int player = 1; player <= kPlayersPerTeam; ++player) {
    const RobotId id{TeamColour::kRed, player};
    ids.push_back(id);
    brains.push_back(std::make_unique<robot::RobotBrain>(id, team, setup.robot, setup.field, setup.robot_distance,
                                                         setup.seed));
    if (setup.camera == CameraMode::kImage) brains.back()->set_colour_table(setup.colour_table);
  }
  for (int w = 0; w < kMaxRobots; ++w) world.set_active(w, w < kPlayersPerTeam);
  for (const RobotId& id : ids) {
    world.place_robot(id.wire(), kickoff_pose(setup.field, id, /*attacks_yellow=*/true, /*kicking_off=*/true));
  }
  world.place_ball({0.0, 0.0});

  const int64_t total = spec.set_ticks + static_cast<int64_t>(std::llround(spec.duration_s / kTickS));
  Errors errors;
  std::vector<TraceRow> trace;
  std::array<worldsim::RobotCommand, kMaxRobots> commands{};
  for (int64_t tick = 0; tick < total; ++tick) {
    if (world.ball_in_goal()) world.place_ball({0.0, 0.0});
    const GameState game = game_at(tick, spec.set_ticks, TeamColour::kRed);
    const worldsim::Scene scene = worldsim::scene_of(world);
    const double t_s = static_cast<double>(tick - spec.set_ticks) * kTickS;
    for (size_t k = 0; k < ids.size(); ++k) {
      const int wire = ids[k].wire();
      const robot::RobotInputs in = sim::robot_inputs(world, camera, scene, wire, game);
      const robot::RobotOutputs out = brains[k]->step(in);
      if (game.state == PlayState::kPlaying) {
        const Pose2D truth = world.robot(wire).pose;
        errors.add(out.belief.pose, truth);
        errors.add_ball(out.belief.ball_known, out.belief.ball_m, world.ball().position_m);
        if (spec.trace) {
          robot::WorldState state;
          state.pose = out.belief.pose;
          state.pose_confidence = out.belief.pose_confidence;
          trace.push_back(trace_row(t_s, wire, truth, state, out.trace.percepts, setup.field));
        }
      }
      commands[wire] = sim::body_command(out);  // leg frames: a world with legs on moves the body by them
      if (game.state == PlayState::kPlaying) glance_head(spec, k, t_s, setup.robot, &commands[wire]);
    }
    world.step(commands);
  }
  ScenarioResult r = summarise(method, spec.kind, errors);
  r.trace = std::move(trace);
  return r;
}

}  // namespace

const char* scenario_name(ScenarioKind s) {
  switch (s) {
    case ScenarioKind::kFigureEight:
      return "figure_eight";
    case ScenarioKind::kKidnap:
      return "kidnap";
    case ScenarioKind::kBlocked:
      return "blocked";
    case ScenarioKind::kChase:
      return "chase";
  }
  return "figure_eight";
}

std::optional<ScenarioKind> parse_scenario(const std::string& name) {
  for (ScenarioKind k :
       {ScenarioKind::kFigureEight, ScenarioKind::kKidnap, ScenarioKind::kBlocked, ScenarioKind::kChase}) {
    if (name == scenario_name(k)) return k;
  }
  return std::nullopt;
}

ScenarioSpec default_spec(ScenarioKind kind) {
  ScenarioSpec s;
  s.kind = kind;
  switch (kind) {
    case ScenarioKind::kFigureEight:
      s.duration_s = 60.0;
      break;
    case ScenarioKind::kKidnap:
      s.duration_s = 30.0;
      s.kidnap_at_s = 12.0;
      break;
    case ScenarioKind::kBlocked:
      s.duration_s = 40.0;
      break;
    case ScenarioKind::kChase:
      s.duration_s = 40.0;
      break;
  }
  return s;
}

ScenarioResult run_scenario(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec) {
  if (spec.kind == ScenarioKind::kChase) return run_chase(setup, method, spec);
  return run_scripted(setup, method, spec);
}

std::optional<size_t> first_stable(const std::vector<bool>& ok, size_t from, size_t hold) {
  size_t run = 0;
  for (size_t i = from; i < ok.size(); ++i) {
    run = ok[i] ? run + 1 : 0;
    if (run >= std::max<size_t>(hold, 1)) return i + 1 - run;
  }
  return std::nullopt;
}

}  // namespace legged::eval
