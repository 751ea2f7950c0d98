#include "launch/eval/walk_eval.h"

#include <cmath>

#include "engine/session.h"
#include "robot/motion/pwalk/pwalk.h"

namespace legged::eval {
namespace {

namespace pw = legged::robot::pwalk;

constexpr int kRobot = 0;  // red-1

// b expressed in the frame of a.
Pose2D relative(const Pose2D& a, const Pose2D& b) {
  const Vec2 d = Vec2{b.x_m - a.x_m, b.y_m - a.y_m}.rotated(-a.heading_rad);
  return {d.x, d.y, normalize_angle_rad(b.heading_rad - a.heading_rad)};
}

WalkTrialSpec trial(const std::string& name, WalkType walk_type, double fwd, double left, double turn) {
  WalkTrialSpec t;
  t.name = name;
  t.params = pw::default_params(walk_type);
  t.params.forward_cm = fwd;
  t.params.left_cm = left;
  t.params.turn_ccw_deg = turn;
  if (left != 0.0) t.start = {-0.5, -0.4, 0.0};
  if (turn != 0.0 && fwd == 0.0) t.start = {0.0, 0.0, 0.0};
  return t;
}

}  // namespace

worldsim::PhysicsDef WalkEvalSetup::default_walk_physics() {
  worldsim::PhysicsDef p;
  p.legs_move_bodies = true;  // the default; said here because the harness needs it
  return p;
}

std::vector<WalkTrialSpec> default_walk_trials() {
  return {
      trial("fast_trot_forward", WalkType::kFastTrot, 10.0, 0.0, 0.0),
      trial("fast_trot_sideways", WalkType::kFastTrot, 0.0, 4.0, 0.0),
      trial("fast_trot_turn", WalkType::kFastTrot, 0.0, 0.0, 30.0),
      trial("trot_forward", WalkType::kTrot, 10.0, 0.0, 0.0),
      trial("trot_sideways", WalkType::kTrot, 0.0, 4.0, 0.0),
      trial("trot_turn", WalkType::kTrot, 0.0, 0.0, 40.0),
  };
}

WalkTrialResult run_walk_trial(const WalkEvalSetup& setup, const WalkTrialSpec& spec) {
  pw::PWalkConfig config;
  config.head = setup.robot.head;
  config.calibration = setup.robot.odometry_calibration;
  pw::PWalk walk(config);

  // red-1 alone on the field, the ball in a corner; PWalk answers in place
  // of a brain, through the wire as a robot's answer goes.
  engine::SessionDef def;
  def.world.field = setup.field;
  def.world.robot = setup.robot;
  def.world.physics = setup.physics;
  def.world.seed = setup.seed;
  def.ball_m = {setup.field.half_length_m() - 0.1, setup.field.half_width_m() - 0.1};
  engine::ScriptedRobotDef robot;
  robot.id = *RobotId::from_wire(kRobot);
  robot.pose = spec.start;
  robot.script = [&walk, &spec](const robot::RobotInputs&, int64_t) {
    walk.request(spec.params);
    const auto frames = walk.next_tick();
    robot::RobotOutputs out;
    for (int k = 0; k < kSubstepsPerTick; ++k) {
      out.frames[k].leg_rad = frames[k].leg_rad;
      out.frames[k].head_tilt_rad = frames[k].head_tilt_rad;
      out.frames[k].head_pan_rad = frames[k].head_pan_rad;
      out.frames[k].head_roll_rad = frames[k].head_roll_rad;
      out.frames[k].mouth_rad = frames[k].mouth_rad;
    }
    out.walk.walk_type = spec.params.walk_type;
    return out;
  };
  def.scripted.push_back(std::move(robot));
  engine::Session session(std::move(def));
  const auto no_game = [](RobotId, int64_t) { return GameState(); };

  const int warmup = static_cast<int>(std::lround(setup.warmup_s / kTickS));
  const int measured = static_cast<int>(std::lround(setup.measure_s / kTickS));

  WalkTrialResult r;
  r.name = spec.name;
  r.walk_type = spec.params.walk_type;
  r.pg = spec.params.pg;
  const double step_min = spec.params.pg * pw::kFrameS / 60.0;
  r.commanded_forward_cm_per_min = spec.params.forward_cm / step_min;
  r.commanded_left_cm_per_min = spec.params.left_cm / step_min;
  r.commanded_turn_deg_per_s = spec.params.turn_ccw_deg / (spec.params.pg * pw::kFrameS);

  Pose2D odo;            // PWalk's estimate, in the frame of the measurement's start
  Pose2D truth_start;
  double sum_dx = 0, sum_dy = 0, sum_dh = 0, odo_heading = 0;
  for (int t = 0; t < warmup + measured; ++t) {
    const Pose2D before = session.world().robot(kRobot).pose;
    if (t == warmup) truth_start = before;
    if (Status st = session.step(no_game); !st.ok()) {
      r.error = st.message();
      return r;
    }
    if (t < warmup) continue;
    for (const pw::FrameTrace& f : walk.last_tick_trace()) {
      if (f.clamped[0] || f.clamped[1] || f.clamped[2] || f.clamped[3]) ++r.clamped_frames;
    }
    const Pose2D d = relative(before, session.world().robot(kRobot).pose);
    sum_dx += d.x_m;
    sum_dy += d.y_m;
    sum_dh += d.heading_rad;
    r.distance_m += std::hypot(d.x_m, d.y_m);
    const pw::Odometry o = walk.last_tick_odometry();
    odo = odo.moved_by(o.dx_m, o.dy_m, o.dheading_rad);
    odo_heading += o.dheading_rad;
  }
  const double minutes = setup.measure_s / 60.0;
  r.forward_cm_per_min = sum_dx * 100.0 / minutes;
  r.left_cm_per_min = sum_dy * 100.0 / minutes;
  r.turn_deg_per_s = rad_to_deg(sum_dh) / setup.measure_s;
  r.turned_deg = rad_to_deg(sum_dh);
  const Pose2D truth = relative(truth_start, session.world().robot(kRobot).pose);
  r.odometry_position_error_m = std::hypot(odo.x_m - truth.x_m, odo.y_m - truth.y_m);
  r.odometry_position_error_pct = r.distance_m > 0.05 ? 100.0 * r.odometry_position_error_m / r.distance_m : 0.0;
  r.odometry_heading_error_deg = rad_to_deg(odo_heading - sum_dh);
  r.odometry_heading_error_deg_per_turn =
      std::abs(r.turned_deg) > 30.0 ? r.odometry_heading_error_deg / (std::abs(r.turned_deg) / 360.0) : 0.0;
  return r;
}

}  // namespace legged::eval
