// The loc-eval harness (contract in loc_eval.h).
#include "launch/eval/loc_eval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>

#include "common/core/geometry.h"
#include "common/core/statistics.h"
#include "common/field/kickoff.h"
#include "engine/session.h"
#include "robot/behaviour/behaviour.h"
#include "robot/core/robot_brain.h"
#include "worldsim/physics/world.h"

namespace legged::eval {

namespace {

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

// The session of a scenario: the world with legs on when the team walks
// with PWalk (its legs move the body; the thin stage's standing legs would
// not, so its walk request drives the body directly), the camera, the
// table and the curve the robots play with.
engine::SessionDef session_def(const LocEvalSetup& setup) {
  engine::SessionDef def;
  def.world = world_def(setup);
  def.world.physics.legs_move_bodies = setup.team.walk.motion == WalkMotion::kPWalk;
  def.camera = setup.camera;
  def.colour_table = setup.camera == CameraMode::kImage ? setup.colour_table : nullptr;
  def.robot_distance = setup.robot_distance;
  return def;
}

// The scripted robot's behaviour: stand with the head level until PLAYING,
// then the scenario's walk (figure eight, or into the walls) with the head
// scanning; time counts the PLAYING ticks decided.
class ScriptedWalk : public robot::Behaviour {
 public:
  ScriptedWalk(ScenarioKind kind, const TeamConfig& team, const RobotModel& model)
      : kind_(kind), team_(team), model_(model) {}
  robot::BehaviourOutput decide(const robot::WorldState&, const robot::BehaviourInputs& in) override {
    robot::BehaviourOutput out;
    if (in.game.state != PlayState::kPlaying) {
      out.walk = walk_for({}, team_, model_);
      return out;
    }
    const double t_s = static_cast<double>(playing_ticks_++) * kTickS;
    const Rates rates = kind_ == ScenarioKind::kBlocked ? blocked_rates(t_s, model_.walk.max_forward_mps)
                                                        : figure_eight_rates(t_s);
    out.walk = walk_for(rates, team_, model_);
    scan_head(t_s, model_, &out.walk);
    return out;
  }

 private:
  ScenarioKind kind_;
  const TeamConfig& team_;
  const RobotModel& model_;
  int64_t playing_ticks_ = 0;
};

// The chase's scripted landmark glance (loc_eval.h) over the team's own
// behaviour: while robot k glances, its head looks to one side, level.
class GlancingBehaviour : public robot::Behaviour {
 public:
  GlancingBehaviour(std::unique_ptr<robot::Behaviour> inner, const ScenarioSpec& spec, size_t k,
                    const RobotModel& model)
      : inner_(std::move(inner)), spec_(spec), k_(k), model_(model) {}
  robot::BehaviourOutput decide(const robot::WorldState& world, const robot::BehaviourInputs& in) override {
    robot::BehaviourOutput out = inner_->decide(world, in);
    if (in.game.state != PlayState::kPlaying) return out;
    const double t_s = static_cast<double>(playing_ticks_++) * kTickS;
    if (spec_.chase_glance_every_s <= 0.0 || spec_.chase_glance_s <= 0.0) return out;
    // Robots staggered over the period so they do not all look away at once.
    const double offset_s = spec_.chase_glance_every_s * (0.5 + static_cast<double>(k_) / kPlayersPerTeam);
    const double phase_s = std::fmod(t_s + offset_s, spec_.chase_glance_every_s);
    if (phase_s >= spec_.chase_glance_s) return out;
    const double side = phase_s < 0.5 * spec_.chase_glance_s ? 1.0 : -1.0;
    out.walk.head_type = robot::HeadType::kAbsolute;
    out.walk.head_pan_rad = side * 0.8 * model_.head.pan_max_rad;
    out.walk.head_tilt_rad = std::clamp(0.0, model_.head.tilt_min_rad, model_.head.tilt_max_rad);
    return out;
  }

 private:
  std::unique_ptr<robot::Behaviour> inner_;
  const ScenarioSpec& spec_;
  size_t k_;
  const RobotModel& model_;
  int64_t playing_ticks_ = 0;
};

// Steps the session from tick 0 to `total`: before each tick `before(tick)`
// (placements), after it `after(tick, truth of each robot before the step,
// ball before the step)`. An error of the session ends the run.
Status run_ticks(engine::Session* session, int64_t total, int set_ticks, TeamColour kickoff,
                 const std::function<void(int64_t)>& before,
                 const std::function<void(int64_t, const std::array<Pose2D, kMaxRobots>&, const Vec2&)>& after) {
  const auto game_of = [&](RobotId, int64_t tick) { return game_at(tick, set_ticks, kickoff); };
  for (int64_t tick = 0; tick < total; ++tick) {
    before(tick);
    std::array<Pose2D, kMaxRobots> truth;
    for (int w = 0; w < kMaxRobots; ++w) truth[static_cast<size_t>(w)] = session->world().robot(w).pose;
    const Vec2 ball = session->world().ball().position_m;
    if (Status st = session->step(game_of); !st.ok()) return st;
    after(tick, truth, ball);
  }
  return Status::Ok();
}

TraceRow trace_row_of(double t_s, int wire, const Pose2D& truth, const robot::RobotOutputs& out,
                      const FieldModel& field) {
  robot::WorldState state;
  state.pose = out.belief.pose;
  state.pose_confidence = out.belief.pose_confidence;
  TraceRow row = trace_row(t_s, wire, truth, state, out.trace.percepts, field);
  row.update = out.trace.localiser_update;
  return row;
}

// One robot (blue-2) on a scripted walk, its brain's world model on
// the localiser under test.
ScenarioResult run_scripted(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec) {
  const RobotId id{TeamColour::kBlue, 2};
  const int wire = id.wire();
  TeamConfig team = setup.team;
  team.localisation.method = method;
  engine::SessionDef def = session_def(setup);
  engine::SessionRobotDef robot;
  robot.id = id;
  robot.team = team;
  robot.pose = kickoff_pose(setup.field, id, /*attacks_yellow=*/false, /*kicking_off=*/true);
  robot.behaviour = [&] { return std::make_unique<ScriptedWalk>(spec.kind, team, setup.robot); };
  def.robots.push_back(std::move(robot));
  // The ball lies in a corner, out of the scripted paths' way.
  def.ball_m = {-0.8 * setup.field.half_length_m(), 0.75 * setup.field.half_width_m()};
  engine::Session session(std::move(def));

  const int64_t playing_ticks = static_cast<int64_t>(std::llround(spec.duration_s / kTickS));
  const int64_t total = spec.set_ticks + playing_ticks;
  const int64_t kidnap_tick = spec.set_ticks + static_cast<int64_t>(std::llround(spec.kidnap_at_s / kTickS));
  Errors errors;
  std::vector<bool> ok;
  std::vector<TraceRow> trace;
  const Status st = run_ticks(
      &session, total, spec.set_ticks, id.team,
      [&](int64_t tick) {
        if (spec.kind == ScenarioKind::kKidnap && tick == kidnap_tick) {
          const Pose2D p = session.world().robot(wire).pose;
          session.world().place_robot(wire, {-p.x_m, -p.y_m, normalize_angle_rad(p.heading_rad + kPi)});
        }
      },
      [&](int64_t tick, const std::array<Pose2D, kMaxRobots>& truth, const Vec2& ball) {
        if (tick < spec.set_ticks) return;
        const robot::RobotOutputs& out = *session.outputs(wire);
        const Pose2D& me = truth[static_cast<size_t>(wire)];
        errors.add(out.belief.pose, me);
        errors.add_ball(out.belief.ball_known, out.belief.ball_m, ball);
        ok.push_back(errors.position_m.back() < kRecoveredPositionM && errors.heading_rad.back() < kRecoveredHeadingRad);
        const double t_s = static_cast<double>(tick - spec.set_ticks) * kTickS;
        if (spec.trace) trace.push_back(trace_row_of(t_s, wire, me, out, setup.field));
      });
  ScenarioResult r = summarise(method, spec.kind, errors);
  if (!st.ok()) r.error = st.message();
  r.trace = std::move(trace);
  if (spec.kind == ScenarioKind::kKidnap) {
    const size_t from = static_cast<size_t>(std::max<int64_t>(0, kidnap_tick - spec.set_ticks));
    const size_t hold = static_cast<size_t>(std::llround(kRecoveredHoldS / kTickS));
    if (auto at = first_stable(ok, from, hold)) r.kidnap_recovery_s = static_cast<double>(*at - from) * kTickS;
  }
  return r;
}

// Red players 1..3 with full brains chase the ball from the kick-off; the
// ball is put back on the centre spot when it enters a goal.
ScenarioResult run_chase(const LocEvalSetup& setup, LocalisationMethod method, const ScenarioSpec& spec) {
  TeamConfig team = setup.team;
  team.localisation.method = method;
  engine::SessionDef def = session_def(setup);
  for (int player = 1; player <= kPlayersPerTeam; ++player) {
    const RobotId id{TeamColour::kRed, player};
    engine::SessionRobotDef robot;
    robot.id = id;
    robot.team = team;
    robot.pose = kickoff_pose(setup.field, id, /*attacks_yellow=*/true, /*kicking_off=*/true);
    const size_t k = static_cast<size_t>(player - 1);
    robot.behaviour = [&, id, k] {
      return std::make_unique<GlancingBehaviour>(robot::make_behaviour(id, team, setup.robot, setup.field), spec, k,
                                                 setup.robot);
    };
    def.robots.push_back(std::move(robot));
  }
  def.ball_m = {0.0, 0.0};
  engine::Session session(std::move(def));

  const int64_t total = spec.set_ticks + static_cast<int64_t>(std::llround(spec.duration_s / kTickS));
  Errors errors;
  std::vector<TraceRow> trace;
  const Status st = run_ticks(
      &session, total, spec.set_ticks, TeamColour::kRed,
      [&](int64_t) {
        if (session.world().ball_in_goal()) session.world().place_ball({0.0, 0.0});
      },
      [&](int64_t tick, const std::array<Pose2D, kMaxRobots>& truth, const Vec2& ball) {
        if (tick < spec.set_ticks) return;
        const double t_s = static_cast<double>(tick - spec.set_ticks) * kTickS;
        for (int wire = 0; wire < kPlayersPerTeam; ++wire) {
          const robot::RobotOutputs& out = *session.outputs(wire);
          const Pose2D& me = truth[static_cast<size_t>(wire)];
          errors.add(out.belief.pose, me);
          errors.add_ball(out.belief.ball_known, out.belief.ball_m, ball);
          if (spec.trace) trace.push_back(trace_row_of(t_s, wire, me, out, setup.field));
        }
      });
  ScenarioResult r = summarise(method, spec.kind, errors);
  if (!st.ok()) r.error = st.message();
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
