// The localised world model: a Localiser (the seed's method
// or MCL with sensor resetting) for the pose, the seed's BallModel for the
// ball and its ObstacleModel for up to two obstacles, all kept in the TEAM
// frame inside and published in the field frame through WorldState.
//
// REQUIRES (each tick, as WorldModel): the tick's Percepts, the odometry
//           the motion stage reported for the previous tick, the GameState
//           and the tick. Construction: the robot's id, the field, the
//           LocalisationDef (team config) and the robot's seed.
// PROVIDES: WorldState and the Belief for RobotOutputs/RobotStatus:
//   - pose: in every READY or SET tick (the referee places robots there)
//     and on the first update the localiser is reset to kickoff_pose(...),
//     exactly as DeadReckoningWorldModel; those ticks observe nothing.
//     Otherwise the localiser is fed the odometry, then this tick's beacon
//     and goal observations (percepts_adapter.h), and the pose and
//     pose_confidence are its estimate, converted to the field frame.
//   - ball: BallModel (seed 5.3), a team-frame point kept while unseen.
//     relative_m is this tick's sighting when the ball is seen (the
//     behaviour steers on it), else the stored point through the pose.
//     confidence is the BallModel's. last_sighting/age_s as the dead-
//     reckoning model. Forgotten on entering READY.
//   - obstacles: ObstacleModel, fed outside READY/SET with every robot the
//     percepts report (percepts_adapter.h) and by observe_obstacle().
//   - goals and beacons: derive_from_pose (world_model.h).
// The team frame depends on which goal the team attacks; when that changes
// (half time) a fresh localiser is made for the new frame.
// Pure and deterministic: MCL's randomness comes from RngStream(seed,
// kLocalisationStreamBase + wire id).
#pragma once

#include <cstdint>
#include <memory>

#include "robot/localisation/localisation_def.h"
#include "robot/localisation/ball_model.h"
#include "robot/localisation/localiser.h"
#include "robot/localisation/obstacle_model.h"
#include "robot/localisation/world_model.h"

namespace legged::robot {

// Stream ids 110..115 (RngEntity::kRobotBase is 100 + wire id; the
// tournament's is 200): one localisation stream per robot.
constexpr uint64_t kLocalisationStreamBase = 110;

class LocalisedWorldModel : public WorldModel {
 public:
  // method must be kSeed or kMcl (make_world_model handles dead reckoning).
  LocalisedWorldModel(RobotId id, const FieldModel& field, const LocalisationDef& def, uint64_t seed,
                      double tick_s = kTickS);

  void update(const Percepts& percepts, const Odometry& last_tick_odometry, const GameState& game,
              int64_t tick) override;
  const WorldState& state() const override { return state_; }
  void start_unplaced() override { start_unplaced_ = true; }

  // An obstacle sighting (body frame, from the body centre) this tick.
  void observe_obstacle(localisation::ObstacleId obstacle, double distance_m, double bearing_rad);
  const localisation::Localiser& localiser() const { return *localiser_; }
  const char* localiser_update() const override { return localiser_->last_update_name(); }

 private:
  void make_localiser(bool attacks_yellow);

  RobotId id_;
  FieldModel field_;
  LocalisationDef def_;
  uint64_t seed_;
  double tick_s_;
  std::unique_ptr<localisation::Localiser> localiser_;
  int localisers_made_ = 0;
  localisation::BallModel ball_model_;
  localisation::ObstacleModel obstacle_model_;
  WorldState state_;
  bool initialised_ = false;
  bool start_unplaced_ = false;  // start_unplaced(): no pose information at the first update
  PlayState last_play_state_ = PlayState::kInitial;
};

// The world model the team config asks for.
std::unique_ptr<WorldModel> make_world_model(RobotId id, const FieldModel& field, const LocalisationDef& def,
                                             uint64_t seed, double tick_s = kTickS);

}  // namespace legged::robot
