// Bodies moved by their legs: from the joint angles a
// robot commands each 8 ms effector frame, where its paws are, which of
// them stand on the ground, and the planar body motion that keeps those
// paws where they stood.
//
// REQUIRES: the 12 leg joint targets of each frame (FL, FR, RL, RR x A1
//           abductor, A2 rotator, A3 knee; radians, robot/motion/pwalk
//           conventions), the joint motors' speed limit and the ground
//           tolerance (LegDriveDef).
// PROVIDES: LegDrive::frame(): the body motion of the frame, (dx, dy) in
//           metres and dheading in radians, in the body frame at the start
//           of the frame (+x forward, +y left, counter-clockwise).
//
// MODEL. Motors: each joint moves toward its target by at most
// joint_max_speed_radps x 8 ms per frame, so a gait that asks for more
// than the motors give arrives late at touchdown and loses stride. Paws:
// leg_fk() (common/body/leg_kinematics.h) gives each paw in its leg frame,
// placed on the body at the joints of common/body/body_geometry.h (x
// along the body top, y down through it, z out of the side). Ground: the
// body rests on its lowest front paw and its lowest rear paw; the line
// through them (side view) is the ground, which fixes the body's pitch;
// every paw within ground_tolerance_mm of that line stands on the ground. Motion: the
// paws on the ground in both the previous and this frame stay put on the
// carpet, so the body moves by the least-squares planar rigid transform
// (2D Kabsch) that maps their new body-frame ground positions onto their
// old ones; one such paw gives a pure translation, none no motion.
// Positions along the ground are measured in the pitched ground plane.
// Slip is applied by the world (PhysicsDef), not here. Pure and
// deterministic; no allocation.
#pragma once

#include <array>

namespace legged::worldsim {

constexpr int kLegJoints = 12;
using LegJoints = std::array<double, kLegJoints>;

struct LegDriveDef {
  double joint_max_speed_radps = 6.0;  // every leg joint's motor speed limit
  double ground_tolerance_mm = 1.0;    // paws this close to the ground line stand on it
};

// A paw in the body frame: +x forward, +y left of the body centre, +z up
// (body-fixed axes, not yet levelled), millimetres.
struct BodyPointMm {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double z_mm = 0.0;
};
using Paws = std::array<BodyPointMm, 4>;

struct PlanarMotion {
  double dx_m = 0.0;
  double dy_m = 0.0;
  double dheading_rad = 0.0;
};

// Where the four paws are for these joint angles.
Paws paws_in_body(const LegJoints& joints);

// The paws' positions in the ground plane (x along it, y sideways, mm) and
// which of them stand on the ground (see MODEL).
struct GroundContact {
  std::array<double, 4> x_mm{};
  std::array<double, 4> y_mm{};
  std::array<double, 4> height_mm{};
  std::array<bool, 4> on_ground{};
  double pitch_rad = 0.0;  // nose-down positive
};
GroundContact ground_contact(const Paws& paws, double tolerance_mm);

// Least-squares rigid motion of the body that keeps the paws flagged in
// use where they stood: maps (x, y)_now onto (x, y)_before.
PlanarMotion rigid_motion_keeping(const GroundContact& before, const GroundContact& now,
                                  const std::array<bool, 4>& use);

// One robot's legs: the joints the motors reached and the last contact.
class LegDrive {
 public:
  explicit LegDrive(const LegDriveDef& def = LegDriveDef()) : def_(def) {}

  // One 8 ms frame toward target. The first frame after construction or
  // reset() takes the pose at once (the robot was placed standing so).
  PlanarMotion frame(const LegJoints& target);
  // Only the motors of frame(): the joints move toward target (speed
  // limited) and the paws are not looked at (a world with legs off still
  // reports the joints its motors reached).
  void track(const LegJoints& target);
  // Forget the pose (the robot was picked up or silent).
  void reset() { initialised_ = false; }

  // The joints the motors reached (all 0 before the first frame).
  const LegJoints& joints() const { return joints_; }
  const GroundContact& contact() const { return contact_; }

 private:
  LegDriveDef def_;
  bool initialised_ = false;
  LegJoints joints_{};
  GroundContact contact_;
};

}  // namespace legged::worldsim
