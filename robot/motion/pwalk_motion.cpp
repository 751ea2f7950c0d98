#include "robot/motion/pwalk_motion.h"

#include <algorithm>
#include <cmath>

#include "common/core/geometry.h"

namespace legged::robot {
namespace {

constexpr double kFrameS = pwalk::kFrameS;

int team_pg(const TeamWalkDef& walk) {
  const int pg = static_cast<int>(std::lround(walk.pg / 5.0)) * 5;
  return std::clamp(pg, 5, 500);
}

pwalk::PWalkConfig pwalk_config(const RobotModel& model, const TeamWalkDef& walk) {
  pwalk::PWalkConfig c;
  c.head = model.head;
  c.calibration = model.odometry_calibration;
  if (walk.profile && walk.profile->odometry) c.calibration[gait_index(walk.profile->walk_type)] = *walk.profile->odometry;
  return c;
}

double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

pwalk::ParaWalkParams to_para_walk(const WalkCommand& cmd, const TeamWalkDef& walk) {
  const bool head_only = cmd.walk_type == WalkType::kHeadOnly;
  const WalkType walk_type = cmd.walk_type;
  const WalkType stance_type = head_only ? walk.walk_type : walk_type;
  pwalk::ParaWalkParams p = pwalk::default_params(stance_type);
  if (walk.profile && walk.profile->walk_type == stance_type) {
    const WalkProfile& w = *walk.profile;
    p.hf_mm = w.hf_mm;
    p.hb_mm = w.hb_mm;
    p.hdf_mm = w.hdf_mm;
    p.hdb_mm = w.hdb_mm;
    p.ffo_mm = w.ffo_mm;
    p.fso_mm = w.fso_mm;
    p.bfo_mm = w.bfo_mm;
    p.bso_mm = w.bso_mm;
  }
  p.walk_type = walk_type;
  p.pg = team_pg(walk);
  const double step_s = p.pg * kFrameS;
  const double scale = cmd.step_period_s > 0.0 && std::isfinite(cmd.step_period_s) ? step_s / cmd.step_period_s : 1.0;
  p.forward_cm = std::clamp(finite_or_zero(cmd.forward_m_per_step) * scale * 100.0, -10.0, 10.0);
  p.left_cm = std::clamp(finite_or_zero(cmd.left_m_per_step) * scale * 100.0, -8.0, 8.0);
  p.turn_ccw_deg = std::clamp(rad_to_deg(finite_or_zero(cmd.turn_ccw_rad_per_step) * scale), -60.0, 60.0);
  if (head_only) p.forward_cm = p.left_cm = p.turn_ccw_deg = 0.0;
  p.head_type = cmd.head_type == HeadType::kRelative
                    ? pwalk::kHeadRelative
                    : (cmd.head_type == HeadType::kAbsolute ? pwalk::kHeadAbsolute : pwalk::kHeadNone);
  p.tilt_deg = std::clamp(rad_to_deg(finite_or_zero(cmd.head_tilt_rad)), -360.0, 360.0);
  p.pan_deg = std::clamp(rad_to_deg(finite_or_zero(cmd.head_pan_rad)), -360.0, 360.0);
  p.mouth_deg = std::clamp(rad_to_deg(finite_or_zero(cmd.mouth_rad)), -90.0, 90.0);
  return p;
}

PWalkMotion::PWalkMotion(const RobotModel& model, const TeamWalkDef& walk)
    : walk_(walk), pwalk_(pwalk_config(model, walk)) {}

MotionOutput PWalkMotion::step(const WalkCommand& cmd) {
  pwalk_.request(to_para_walk(cmd, walk_));
  const auto frames = pwalk_.next_tick();
  MotionOutput out;
  for (int k = 0; k < kFramesPerTick; ++k) {
    JointAngles& f = out.frames[k];
    f.leg_rad = frames[k].leg_rad;
    f.head_tilt_rad = frames[k].head_tilt_rad;
    f.head_pan_rad = frames[k].head_pan_rad;
    f.head_roll_rad = frames[k].head_roll_rad;
    f.mouth_rad = frames[k].mouth_rad;
  }
  const pwalk::Odometry odo = pwalk_.last_tick_odometry();
  out.odometry = {odo.dx_m, odo.dy_m, odo.dheading_rad};
  return out;
}

}  // namespace legged::robot
