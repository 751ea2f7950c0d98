// Leg kinematics of the ERS-110 leg model (DESIGN section 8; seed appendix
// "Inverse Kinematics", "Limb Plane", "A3", "A1", "A2"). Geometry derivation:
// common/body/GEOMETRY.md.
//
// LEG FRAME (per leg, mm): origin at the shoulder or hip joint; x forward
// along the top of the body, y down along the body's back-to-belly
// direction, z sideways out of the body's side. A left and a right leg use
// the same frame mirrored, so every formula holds for all four legs.
//
// JOINTS (radians, the seed's names):
//   A1  angle of the limb plane out of the body side (abduction); + out.
//   A2  rotation in the x-y plane of the limb plane's projection (swing);
//       + swings the paw forward, for every leg.
//   A3  knee, angle between lower and upper limb in the limb plane.
// In the limb plane, v runs along the upper limb and u across it, and the
// knee hinge sits l3 (the 9 mm knee offset) to the side of the limb, so
//   u = 2 l3 sin^2(A3/2) + l2 sin A3,   v = l1 + 2 l3 sin(A3/2)cos(A3/2) + l2 cos A3,
//   x = u cos A2 + v cos A1 sin A2,  y = -u sin A2 + v cos A1 cos A2,  z = v sin A1
// in the frame in which the knee bends the paw forward. The ERS-110's front
// knees ("elbows") point back and bend the paw forward; its rear knees
// point forward and bend the paw back, so a rear leg applies the same
// equations with x mirrored and reports A2 with the sign flipped back.
//
// IK CONTRACT: leg_ik() picks the one solution in the IK joint box
//   A1 [-10, 90] deg, A2 [-120, 120] deg, A3 [A3_straight, 150] deg,
// where A3_straight (about 15 deg) is the knee angle of greatest reach
// (the hinge offset means the straight leg is not the longest). The box is
// one-to-one onto the reachable workspace: A3 follows from the paw's
// distance alone, A1 = asin(z / v) (v > 0 on the whole box), and A2 is the
// appendix's +-acos((y v cos A1 + u x) / (u^2 + v^2 cos^2 A1)) with the sign
// of (x v cos A1 - u y), computed as one atan2. A target outside the
// workspace (or not finite) is moved onto it, distance first and then the
// angles clamped, and reported with clamped = true; angles are always
// finite and inside the joint limits. leg_fk() accepts the full joint
// limits (A3 down to -30 deg, the hyper-extended side the IK never picks).
// Pure, no allocation.
#pragma once

namespace legged::body {

enum LegId : int { kFrontLeft = 0, kFrontRight = 1, kRearLeft = 2, kRearRight = 3 };
constexpr int kNumLegs = 4;
inline bool is_front(int leg) { return leg == kFrontLeft || leg == kFrontRight; }
inline bool is_left(int leg) { return leg == kFrontLeft || leg == kRearLeft; }

struct LegPointMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double z_mm = 0.0;
};

struct LegAngles {
  double a1_rad = 0.0;
  double a2_rad = 0.0;
  double a3_rad = 0.0;
};

struct JointLimits {
  double a1_min_rad = -0.17453292519943295;  // -10 deg
  double a1_max_rad = 1.5707963267948966;    // +90 deg
  double a2_min_rad = -2.0943951023931953;   // -120 deg
  double a2_max_rad = 2.0943951023931953;    // +120 deg
  double a3_min_rad = -0.52359877559829882;  // -30 deg (FK only)
  double a3_max_rad = 2.6179938779914944;    // +150 deg
};

struct LegModel {
  double upper_mm = 64.0;              // l1, shoulder/hip to knee
  double lower_mm = 70.0;              // l2, knee to paw (76 for a rear leg)
  double knee_offset_mm = 9.0;         // l3, hinge to the side of the limb line
  bool knee_bends_paw_forward = true;  // front legs; rear legs bend it back
  JointLimits limits;
};

LegModel front_leg_model();
LegModel rear_leg_model();
inline LegModel leg_model(int leg) { return is_front(leg) ? front_leg_model() : rear_leg_model(); }

struct LegIkResult {
  LegAngles angles;
  bool clamped = false;  // the target was unreachable and was moved onto the workspace
};

// Paw position of the joint angles (limits not enforced).
LegPointMm leg_fk(const LegAngles& angles, const LegModel& leg);

// Joint angles that put the paw at target (see IK CONTRACT above).
LegIkResult leg_ik(const LegPointMm& target, const LegModel& leg);

// The knee angle of greatest reach, and the reach at the knee limits of the
// IK branch: the workspace is the shell min_reach_mm <= |p| <= max_reach_mm
// cut by the A1 and A2 limits.
double straight_knee_rad(const LegModel& leg);
double max_reach_mm(const LegModel& leg);
double min_reach_mm(const LegModel& leg);

}  // namespace legged::body
