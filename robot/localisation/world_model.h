// The robot's world model: the WorldModel interface that the localisers
// implement (the seed's beacon localisation of section 5, MCL, and dead
// reckoning from the kick-off placement below), and WorldState, the pose
// belief, the ball as a field position and the two goals relative to the
// robot: the seam behaviour reads.
//
// REQUIRES (each tick): the Percepts of the tick's image, the odometry the
//           motion stage reported for the previous tick (robot frame at the
//           start of that tick), the GameState of this tick and the tick.
//           Construction: the robot's id, the field and the tick length.
// PROVIDES: WorldState (below) and the Belief for RobotOutputs/RobotStatus:
//   - pose (field frame): reset to kickoff_pose(field, id, attacks_yellow,
//     kicking_off) in every READY or SET tick (the referee places robots
//     there) and on the first update; otherwise moved by odometry.
//     pose_confidence 1000 after a reset, decaying with the distance and
//     angle dead-reckoned since: 1000*exp(-(metres + 0.2*radians)/2).
//   - ball: when seen, its field position is the sighting through the pose
//     belief; while unseen the field position is kept, so its robot-relative
//     position moves with odometry. The last sighting (as measured, body
//     frame) and its age are kept too. Forgotten on entering READY (the
//     referee re-places the ball). ball confidence: the sighting's BallCF,
//     decaying as exp(-age_s/2) while unseen.
//   - goals: target and own goal relative to the robot (body frame), from
//     this tick's goal sighting when there is one, else from the pose belief
//     and the goal-mouth centres.
// Pure and deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/core/timing.h"
#include "common/field/field_model.h"
#include "robot/core/belief.h"
#include "robot/core/odometry.h"
#include "robot/perception/percepts.h"

namespace legged::robot {

struct BallBelief {
  bool known = false;           // seen at least once since the last forget
  bool seen_now = false;        // seen in this tick's percepts
  Vec2 field_m;                 // field frame
  Vec2 relative_m;              // body frame, from field_m and the pose (or the sighting)
  ObjectPercept last_sighting;  // as measured, body frame of that tick
  int64_t last_seen_tick = -1;
  double age_s = 1e9;           // since the last sighting
  double confidence = 0.0;      // 0..1000
};

struct GoalBelief {
  bool seen_now = false;  // from a sighting this tick (else from the pose)
  Vec2 relative_m;        // body frame: the goal-mouth reference point
  double bearing_rad() const { return relative_m.angle_rad(); }
  double distance_m() const { return relative_m.norm(); }
};

// A beacon relative to the robot, derived geometrically from the pose
// belief and the beacon's known position (seen_now: it is in this tick's
// percepts; relative_m is still the geometric one).
struct BeaconBelief {
  bool seen_now = false;
  Vec2 relative_m;  // body frame
  double bearing_rad() const { return relative_m.angle_rad(); }
  double distance_m() const { return relative_m.norm(); }
};

// An obstacle (a red- or blue-marked robot, seed 9.2.4) as a field point.
struct ObstacleBelief {
  bool known = false;
  Vec2 field_m;
  Vec2 relative_m;  // body frame, from field_m and the pose
  int observations = 0;
};

struct WorldState {
  int64_t tick = -1;
  Pose2D pose;                  // field frame
  double pose_confidence = 0.0; // 0..1000
  bool attacks_yellow = true;
  BallBelief ball;
  GoalBelief target_goal;
  GoalBelief own_goal;
  // Every model fills these too.
  Pose2D pose_team;             // the pose in the team frame (+x toward the target goal)
  Vec2 ball_team_m;             // ball.field_m in the team frame (valid when ball.known)
  std::array<BeaconBelief, 6> beacons;    // FieldModel::beacons() order
  std::array<ObstacleBelief, 2> obstacles;  // [0] red-marked, [1] blue-marked
};

// Fills the derived, pose-dependent parts of a WorldState from its pose,
// ball.field_m and obstacles[i].field_m: pose_team, ball_team_m, the beacon
// beliefs, obstacle relative positions, and the goals (a sighting this tick
// first, else geometric from the pose and the goal-mouth centres).
void derive_from_pose(const FieldModel& field, const Percepts& percepts, WorldState* state);

class WorldModel {
 public:
  virtual ~WorldModel() = default;
  virtual void update(const Percepts& percepts, const Odometry& last_tick_odometry,
                      const GameState& game, int64_t tick) = 0;
  virtual const WorldState& state() const = 0;
  // The robot is put down by hand at a spot it is not told (the seed's
  // challenges): if the first update is not a kick-off placement (READY or
  // SET), the model starts with no pose information instead of assuming
  // the kick-off spot. Dead reckoning has nothing to start from and keeps
  // the kick-off spot.
  virtual void start_unplaced() {}
  // The localiser's Localiser::last_update_name() ("none" without one: dead
  // reckoning). A static string; for traces only.
  virtual const char* localiser_update() const { return "none"; }
  // The belief for RobotOutputs (field frame).
  Belief belief() const;
};

// Dead reckoning from the kick-off placement: odometry only, no landmark.
class DeadReckoningWorldModel : public WorldModel {
 public:
  DeadReckoningWorldModel(RobotId id, const FieldModel& field, double tick_s = kTickS);

  void update(const Percepts& percepts, const Odometry& last_tick_odometry, const GameState& game,
              int64_t tick) override;
  const WorldState& state() const override { return state_; }

 private:
  RobotId id_;
  FieldModel field_;
  double tick_s_;
  WorldState state_;
  bool initialised_ = false;
  PlayState last_play_state_ = PlayState::kInitial;
  double travelled_m_ = 0.0;
  double turned_rad_ = 0.0;
};

}  // namespace legged::robot
