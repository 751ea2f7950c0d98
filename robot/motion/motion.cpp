#include "robot/motion/motion.h"

#include <algorithm>
#include <cmath>

namespace legged::robot {
namespace {

double clamp_abs(double v, double limit) { return std::clamp(v, -std::abs(limit), std::abs(limit)); }

}  // namespace

MotionOutput run_motion(const WalkCommand& cmd, const JointAngles& current, const RobotModel& model,
                        const TeamWalkDef& walk) {
  const HeadDef& head = model.head;
  double tilt_target = current.head_tilt_rad, pan_target = current.head_pan_rad;
  if (cmd.head_type == HeadType::kAbsolute) {
    tilt_target = cmd.head_tilt_rad;
    pan_target = cmd.head_pan_rad;
  } else if (cmd.head_type == HeadType::kRelative) {
    tilt_target += cmd.head_tilt_rad;
    pan_target += cmd.head_pan_rad;
  }
  tilt_target = std::clamp(tilt_target, head.tilt_min_rad, head.tilt_max_rad);
  pan_target = std::clamp(pan_target, head.pan_min_rad, head.pan_max_rad);
  const double max_move_rad = head.max_speed_radps * kTickS;
  const double tilt_move = clamp_abs(tilt_target - current.head_tilt_rad, max_move_rad);
  const double pan_move = clamp_abs(pan_target - current.head_pan_rad, max_move_rad);

  MotionOutput out;
  for (int k = 0; k < kFramesPerTick; ++k) {
    const double f = static_cast<double>(k + 1) / kFramesPerTick;
    JointAngles& frame = out.frames[k];
    frame.leg_rad = kStandingLegRad;
    frame.head_tilt_rad = std::clamp(current.head_tilt_rad + f * tilt_move, head.tilt_min_rad, head.tilt_max_rad);
    frame.head_pan_rad = std::clamp(current.head_pan_rad + f * pan_move, head.pan_min_rad, head.pan_max_rad);
    frame.head_roll_rad = 0.0;
    frame.mouth_rad = cmd.mouth_rad;
  }

  if (cmd.walk_type != WalkType::kHeadOnly) {
    const double period_s = cmd.step_period_s > 0.0 ? cmd.step_period_s : walk.step_period_s();
    const double forward_mps = clamp_abs(cmd.forward_m_per_step / period_s, model.walk.max_forward_mps);
    const double left_mps = clamp_abs(cmd.left_m_per_step / period_s, model.walk.max_left_mps);
    const double turn_radps = clamp_abs(cmd.turn_ccw_rad_per_step / period_s, model.walk.max_turn_radps);
    out.odometry = {forward_mps * kTickS, left_mps * kTickS, turn_radps * kTickS};
  }
  return out;
}

}  // namespace legged::robot
