#include "launch/eval/kick_eval.h"

#include <cmath>
#include <memory>

#include "common/core/rng.h"
#include "engine/session.h"
#include "robot/motion/pwalk/kick.h"
#include "robot/motion/pwalk_motion.h"

namespace legged::eval {
namespace {

constexpr int kKicker = 0;  // red-1
constexpr uint64_t kPlacementStream = 0x4B49434BULL;  // the ball's gap and jitter; no world stream uses it

robot::WalkCommand stand(const TeamConfig& team) {
  robot::WalkCommand w;
  w.walk_type = team.walk.walk_type;
  w.step_period_s = team.walk.step_period_s();
  return w;
}

}  // namespace

uint64_t kick_eval_seed(uint64_t seed, int offset_index, int kick) {
  RngStream r(seed, static_cast<uint64_t>(offset_index) * 100003u + static_cast<uint64_t>(kick));
  return r.next_u64();
}

KickOffsetResult run_kicks(const KickEvalSetup& setup, double offset_mm, int offset_index) {
  KickOffsetResult out;
  out.offset_mm = offset_mm;
  const double radius_m = setup.field.def().ball_diameter_m / 2.0;
  const double front_m = setup.robot.body.length_m / 2.0;
  const int settle = static_cast<int>(std::lround(setup.settle_s / kTickS));
  const int measured = static_cast<int>(std::lround(setup.measure_s / kTickS));
  double sum_distance = 0.0, sum_angle = 0.0;
  for (int k = 0; k < setup.kicks; ++k) {
    const uint64_t seed = kick_eval_seed(setup.seed, offset_index, k);
    RngStream place(seed, kPlacementStream);
    const double gap_m = 0.001 * place.uniform(0.0, setup.max_gap_mm);
    const double lateral_m = 0.001 * (offset_mm + place.uniform(-setup.jitter_mm, setup.jitter_mm));

    robot::PWalkMotion motion(setup.robot, setup.team.walk);
    engine::SessionDef def;
    def.world.field = setup.field;
    def.world.robot = setup.robot;
    def.world.physics = setup.physics;
    def.world.seed = seed;
    const Pose2D pose{0.0, 0.0, 0.0};
    def.ball_m = {front_m + radius_m + gap_m, lateral_m};
    engine::ScriptedRobotDef robot;
    robot.id = *RobotId::from_wire(kKicker);
    robot.pose = pose;
    bool kick_started = false;
    robot.script = [&](const robot::RobotInputs&, int64_t tick) {
      robot::WalkCommand w = stand(setup.team);
      // Asked from the settle on until PWalk plays the kick's first pose
      // (it takes a leg request at its next home position).
      if (tick >= settle && !kick_started) w.walk_type = WalkType::kKick;
      const robot::MotionOutput m = motion.step(w);
      for (const robot::JointAngles& f : m.frames) kick_started = kick_started || f.leg_rad == robot::pwalk::kick_sets_rad()[0];
      robot::RobotOutputs o;
      o.frames = m.frames;
      o.walk = w;
      return o;
    };
    def.scripted.push_back(std::move(robot));
    engine::Session session(std::move(def));
    const auto no_game = [](RobotId, int64_t) { return GameState(); };
    // The ball is held at the chest while the robot settles into its stance.
    for (int t = 0; t < settle + measured; ++t) {
      if (t < settle) session.world().place_ball({front_m + radius_m + gap_m, lateral_m});
      if (Status st = session.step(no_game); !st.ok()) {
        out.error = st.message();
        return out;
      }
    }
    const Vec2 start{front_m + radius_m + gap_m, lateral_m};
    const Vec2 moved = session.world().ball().position_m - start;
    KickOutcome o;
    o.distance_m = moved.x;
    o.angle_rad = std::atan2(moved.y, moved.x);
    o.success = moved.x >= kSuccessDistanceM && std::abs(o.angle_rad) <= kSuccessAngleRad;
    out.successes += o.success ? 1 : 0;
    sum_distance += moved.norm();
    sum_angle += std::abs(o.angle_rad);
    out.kicks.push_back(o);
  }
  if (!out.kicks.empty()) {
    out.mean_distance_m = sum_distance / out.kicks.size();
    out.mean_abs_angle_deg = rad_to_deg(sum_angle / out.kicks.size());
  }
  return out;
}

}  // namespace legged::eval
