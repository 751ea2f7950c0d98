#include "robot/motion/pwalk/pwalk.h"

#include "common/core/geometry.h"
#include "robot/motion/pwalk/kick.h"

namespace legged::robot::pwalk {
namespace {

// FL and RR share the counter; FR and RL run half a cycle (PG frames) later.
bool leads(int leg) { return leg == body::kFrontLeft || leg == body::kRearRight; }

}  // namespace

PWalk::PWalk(const PWalkConfig& config) : config_(config), active_(default_params(WalkType::kTrot)) {
  // Start standing: every paw at its home on the ground, body level at the
  // trot stance.
  const double pitch = body::body_pitch_rad(active_.hf_mm, active_.hb_mm);
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const bool front = body::is_front(leg);
    const body::GroundPointMm home{front ? active_.ffo_mm : active_.bfo_mm, front ? active_.fso_mm : active_.bso_mm,
                                   0.0};
    const body::LegPointMm p = body::ground_to_leg(home, front ? active_.hf_mm : active_.hb_mm, pitch);
    const body::LegAngles a = body::leg_ik(p, front ? config_.front_leg : config_.rear_leg).angles;
    legs_rad_[3 * leg] = a.a1_rad;
    legs_rad_[3 * leg + 1] = a.a2_rad;
    legs_rad_[3 * leg + 2] = a.a3_rad;
  }
}

void PWalk::request(const ParaWalkParams& params) {
  last_request_status_ = validate(params);
  if (!last_request_status_.ok()) return;
  if (params.walk_type != WalkType::kHeadOnly) {
    pending_legs_ = params;
    has_pending_legs_ = true;
  }
  if (params.head_type != kHeadNone) {
    pending_head_ = params;
    has_pending_head_ = true;
  }
}

void PWalk::start_half_cycle() {
  const ParaWalkParams& p = pending_legs_;
  has_pending_legs_ = false;
  if (p.walk_type == WalkType::kKick) {
    kick_frame_ = 0;
    return;
  }
  // The phase carries over as "which half", so a new PG keeps the pairs at
  // their home positions.
  active_ = p;
  stepping_ = true;
  frame_in_half_ = 0;
  step_motion_ = {p.forward_cm * 10.0, p.left_cm * 10.0, deg_to_rad(p.turn_ccw_deg)};
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const bool front = body::is_front(leg);
    locus_[leg] = make_paw_locus(leg, step_motion_, front ? p.ffo_mm : p.bfo_mm, front ? p.fso_mm : p.bso_mm,
                                 front ? p.hdf_mm : p.hdb_mm);
  }
}

void PWalk::walk_frame(FrameTrace* trace) {
  const ParaWalkParams& p = active_;
  ++frame_in_half_;
  const int t = half_ * p.pg + frame_in_half_;  // 1..2PG
  const double canter = p.walk_type == WalkType::kFastTrot ? canter_offset_mm(p.pg, t) : 0.0;
  const double hf = p.hf_mm + canter, hb = p.hb_mm + canter;
  const double pitch = body::body_pitch_rad(p.hf_mm, p.hb_mm);  // the canter lifts both ends alike
  trace->walking = true;
  trace->step = t;
  trace->pg = p.pg;
  trace->hf_mm = hf;
  trace->hb_mm = hb;
  for (int leg = 0; leg < body::kNumLegs; ++leg) {
    const bool front = body::is_front(leg);
    const body::GroundPointMm g = locus_point(locus_[leg], p.pg, leads(leg) ? t : t + p.pg);
    const body::LegIkResult ik =
        body::leg_ik(body::ground_to_leg(g, front ? hf : hb, pitch), front ? config_.front_leg : config_.rear_leg);
    legs_rad_[3 * leg] = ik.angles.a1_rad;
    legs_rad_[3 * leg + 1] = ik.angles.a2_rad;
    legs_rad_[3 * leg + 2] = ik.angles.a3_rad;
    trace->paw[leg] = g;
    trace->clamped[leg] = ik.clamped;
  }
}

std::array<JointFrame, kFramesPerTick> PWalk::next_tick() {
  std::array<HeadPose, kFramesPerTick> head;
  if (has_pending_head_) {
    const ParaWalkParams& h = pending_head_;
    head = plan_head_tick(head_, h.head_type, h.tilt_deg, h.pan_deg, config_.head);
    mouth_rad_ = deg_to_rad(h.mouth_deg);
    has_pending_head_ = false;
  } else {
    head.fill(head_);
  }


  Pose2D moved;  // the body at the end of each frame, in the tick's start frame
  std::array<JointFrame, kFramesPerTick> frames;
  for (int i = 0; i < kFramesPerTick; ++i) {
    FrameTrace& trace = trace_[i];
    trace = FrameTrace();
    if (kick_frame_ < 0) {
      const bool at_home = !stepping_ || frame_in_half_ >= active_.pg;
      if (at_home && stepping_) {  // a half cycle just ended
        half_ ^= 1;
        frame_in_half_ = 0;
        stepping_ = false;
      }
      if (at_home && has_pending_legs_) start_half_cycle();
    }
    if (kick_frame_ >= 0) {
      legs_rad_ = kick_sets_rad()[kick_frame_ / kKickFramesPerSet];
      if (++kick_frame_ == kKickFrames) kick_frame_ = -1;
    } else if (stepping_) {
      walk_frame(&trace);
      const OdometryCalibration& cal = config_.calibration[active_.walk_type == WalkType::kFastTrot ? 0 : 1];
      const double pg = active_.pg;
      const double forward_m = (cal.forward_gain * step_motion_.forward_mm * 0.1 + cal.forward_offset_cm) * 0.01;
      const double left_m = (cal.left_gain * step_motion_.left_mm * 0.1 + cal.left_offset_cm) * 0.01;
      const double turn_rad = cal.turn_gain * step_motion_.turn_ccw_rad + deg_to_rad(cal.turn_offset_deg);
      moved = moved.moved_by(forward_m / pg, left_m / pg, turn_rad / pg);
    }
    JointFrame& f = frames[i];
    f.leg_rad = legs_rad_;
    f.head_tilt_rad = head[i].tilt_rad;
    f.head_pan_rad = head[i].pan_rad;
    f.head_roll_rad = 0.0;
    f.mouth_rad = mouth_rad_;
  }
  head_ = head[kFramesPerTick - 1];
  odometry_ = {moved.x_m, moved.y_m, moved.heading_rad};
  return frames;
}

}  // namespace legged::robot::pwalk
