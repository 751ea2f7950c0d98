// The simulated field (Box2D): walls following the angled border, goals,
// beacons, the ball and six robot bodies, stepped in lockstep ticks.
//
// REQUIRES: a WorldDef (field, robot model, physics parameters, seed) and,
//           each tick, one RobotCommand per robot (wire id 0..5).
// PROVIDES: the exact state after each 40 ms tick (5 substeps of 8 ms),
//           goal detection, and a hash of the state for determinism checks.
//
// Deterministic: the same WorldDef (seed included) and command sequence
// give bit-identical states. No wall clock, no global state; the only
// randomness, walk slip, comes from RngStream(seed, kWorld); the kick's
// draws come from their own stream (kKickStreamOffset), so they never shift
// the slip sequence.
// By default (PhysicsDef::legs_move_bodies) a body is moved by its legs
// (leg_locomotion.h): each 8 ms effector frame, the commanded leg joints
// (through the motors' speed limit) place the paws, and the body moves so
// the paws on the ground stay put, less the slip. The walk request in a
// RobotCommand (walk_type, forward/left/turn) is then never read: it stays
// in the ActuatorCommand for logs. With legs_move_bodies off (`worldsim
// --legs off`, for robots on the thin motion stage) a body follows the
// commanded walk velocity directly (capped by RobotModel::walk) instead.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include "common/config/robot_model.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/core/timing.h"
#include "common/core/walk_type.h"
#include "common/field/field_model.h"
#include "worldsim/physics/leg_ball_contact.h"

namespace legged::worldsim {

enum class KickModel { kTriggered, kLegContact };

struct PhysicsDef {
  // Walk slip: per robot and tick the achieved body speed is the commanded
  // one times (1 + N(0, fraction)), drawn from the world's seeded stream.
  double walk_speed_noise_fraction = 0.08;
  double walk_turn_noise_fraction = 0.10;
  double ball_mass_kg = 0.05;
  double ball_linear_damping = 0.6;     // rolling friction on carpet (1/s)
  double ball_restitution = 0.6;        // against walls and robots
  double robot_restitution = 0.1;
  double wall_friction = 0.2;
  double robot_speed_gain = 20.0;       // 1/s: how fast a body reaches its commanded velocity
  double ball_rolling_decel_mps2 = 0.08;         // constant rolling resistance: a slow ball comes to rest
  double ball_restitution_threshold_mps = 0.05;  // slower impacts do not bounce
  double goal_restitution = 0.05;       // the goal's net swallows the ball instead of bouncing it out
  double ball_friction = 0.2;
  double robot_friction = 0.3;

  // Bodies moved by legs (leg_locomotion.h), the default. Off: the direct
  // walk (velocities from the walk request).
  // On: a robot's body follows its leg frames (RobotCommand::leg_frames);
  // a robot without them stands still. walk_speed_noise_fraction and
  // walk_turn_noise_fraction still scale each tick's motion (random slip);
  // leg_slip_fraction is the mean part of the stride lost on the carpet.
  // Calibrated by `legged walk-eval` so the seed's parameters give the
  // seed's speeds (fast trot ~1200 cm/min, trot ~850 cm/min).
  bool legs_move_bodies = true;
  double leg_joint_max_speed_dps = 400.0;  // every leg motor's speed limit
  double leg_slip_fraction = 0.02;          // 0..1 of the paws' motion lost
  double leg_ground_tolerance_mm = 1.0;     // paws this close to the ground support the body

  // The kick: when the front legs come down (the commanded front rotators
  // A2 drop by more than kick_trigger_drop_rad from one frame to the next,
  // which only the kick's jump between its two poses does; the walk type
  // of the request is not looked at) with the ball's centre in the chest zone (from the
  // body's front edge up to kick_zone_depth_m ahead of it, within
  // kick_zone_half_width_m of the body axis), the ball is kicked with
  // probability kick_success_probability (seed 6.4: about 80 %): it leaves
  // at kick_speed_mps along the body heading turned by N(0,
  // kick_direction_sd_rad). A failed kick leaves the ball where it is.
  // Needs leg frames; the direct walk's standing legs never trigger it.
  double kick_success_probability = 0.8;
  double kick_speed_mps = 1.6;
  double kick_direction_sd_rad = 0.12;
  double kick_zone_depth_m = 0.10;
  double kick_zone_half_width_m = 0.05;
  double kick_trigger_drop_rad = 0.5;

  // How the ball is kicked. kTriggered: the trigger, chest zone, success
  // probability and fixed speed above. kLegContact: none of those: every
  // frame the front forearms the motors reached push the ball where they
  // touch it (leg_ball_contact.h), kick or walk, so how hard and where a
  // kick goes comes from the kick's poses and the motors' speed; needs
  // legs_move_bodies. Then a push that takes the ball from below
  // kick_count_speed_mps to above it counts as a kick (RobotState::kicks).
  KickModel kick_model = KickModel::kTriggered;
  LegBallContactDef leg_ball_contact;
  double kick_count_speed_mps = 0.5;
};

// RngStream(seed, RngEntity::kWorld, kKickStreamOffset): the kick's draws.
// (PhysicsDef::kick_model kTriggered only.)
constexpr uint64_t kKickStreamOffset = 1000;

struct WorldDef {
  FieldModel field;
  RobotModel robot;
  PhysicsDef physics;
  uint64_t seed = 1;
};

// What one robot asks of its body for the coming tick.
struct RobotCommand {
  bool present = false;          // false: the robot did not answer; it stands still
  double forward_mps = 0.0;      // body frame, +x forward
  double left_mps = 0.0;         // body frame, +y left
  double turn_radps = 0.0;       // counter-clockwise
  double head_tilt_rad = 0.0;    // targets, clamped to RobotModel::head
  double head_pan_rad = 0.0;
  double mouth_rad = 0.0;
  // The 5 effector frames' leg joint targets (FL, FR, RL, RR x A1, A2, A3,
  // radians), used when PhysicsDef::legs_move_bodies and by the kick.
  // Legs on: these are all the world reads of the robot's motion, the
  // walk fields (forward/left/turn, walk_type) only with legs off.
  bool has_leg_frames = false;
  std::array<std::array<double, 12>, kSubstepsPerTick> leg_frames{};
  std::optional<WalkType> walk_type = WalkType::kTrot;  // the WalkRequest's (logs); nullopt: an octet of none
};

struct RobotState {
  RobotId id;
  Pose2D pose;                   // field frame, body centre
  Vec2 velocity_mps;
  double omega_radps = 0.0;
  double head_tilt_rad = 0.0;    // actual, after the servo speed limit
  double head_pan_rad = 0.0;
  double mouth_rad = 0.0;
  // The leg joints the motors reached (FL, FR, RL, RR x A1, A2, A3; each
  // moves toward its commanded target at most leg_joint_max_speed_dps),
  // with legs on or off; all 0 until the robot sends leg frames.
  std::array<double, 12> leg_rad{};
  bool active = true;            // on the field (false: removed, e.g. penalised)
  bool answered = true;          // its command for the last tick arrived
  int kicks = 0;                 // kicks that launched the ball (for tests and tools)
  int failed_kicks = 0;          // strikes with the ball in the chest zone that missed
};

struct BallState {
  Vec2 position_m;
  Vec2 velocity_mps;
};

class World {
 public:
  explicit World(const WorldDef& def);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Teleports (the referee places robots by hand, as in 2000). Velocities
  // are zeroed. An inactive robot is parked off the field and ignores
  // commands until made active again.
  void place_robot(int wire_id, const Pose2D& pose);
  void place_ball(const Vec2& position_m);
  // Gives the ball a velocity (a kick, a test shot). While paused it is kept
  // and takes effect when physics resumes.
  void set_ball_velocity(const Vec2& velocity_mps);
  void set_active(int wire_id, bool active);
  void set_paused(bool paused);  // paused: tick advances, physics frozen

  // Advances one tick. commands is indexed by robot wire id.
  void step(const std::array<RobotCommand, kMaxRobots>& commands);

  int64_t tick() const;
  double sim_time_s() const;
  bool paused() const;
  const BallState& ball() const;
  // velocity_mps is in the field frame. An inactive robot's pose is its
  // parking place off the field.
  const RobotState& robot(int wire_id) const;
  // The goal the ball centre is inside now, if any.
  std::optional<GoalColour> ball_in_goal() const;
  // FNV-1a over the exact state (tick, ball, robots).
  uint64_t state_hash() const;

  const WorldDef& def() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Default kick-off-free starting placement used before the referee places
// anything: red on the -x half, blue on the +x half. It is the kick-off
// placement with red attacking yellow and kicking off.
Pose2D default_start_pose(const FieldModel& field, RobotId id);

// Where an inactive robot's body waits: beyond the +y side wall, one spot per
// wire id, clear of the beacons and of each other.
Pose2D parking_pose(const FieldModel& field, int wire_id);

}  // namespace legged::worldsim
