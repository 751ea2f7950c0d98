// A set piece on the lockstep engine: the world's and the robots' parts of
// the tick function exactly as a match runs them (engine/in_process_match.h:
// SensorFrame(t) from the world's renderer, run_robot_tick() on it, the
// ActuatorCommand(t) back as wire values, apply_tick()), with the referee's
// part replaced by the caller: it says which GameState each robot is told
// each tick (as a GameState sample, converted as on the wire) and may place
// bodies and the ball between ticks, as the referee's hands do. For the
// evaluation tools' set pieces: a penalty kick, a walk, a challenge.
//
// Only the robots named in the definition take part: those with a brain,
// scripted robots (the caller's script answers in place of a brain: given
// the robot's inputs off its SensorFrame, it returns the outputs whose
// ActuatorCommand goes to the world as a brain's does, through the wire's
// values), and standing bodies (on the field, answering nothing:
// obstacles); the others are inactive (parked off the field by the world).
// No team messages.
//
// Ownership: Session owns the world, the renderer and the brains. Not
// thread-safe: one thread steps it.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "robot/core/team_config.h"
#include "common/core/game_state.h"
#include "common/core/geometry.h"
#include "common/core/robot_id.h"
#include "common/core/status.h"
#include "robot/core/robot_brain.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/vision/colour_table.h"
#include "worldsim/camera/camera_mode.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/journal/tick_inputs.h"
#include "worldsim/physics/world.h"

namespace legged::engine {

struct SessionRobotDef {
  RobotId id;
  TeamConfig team;
  Pose2D pose;  // where it is put down before tick 0
  // Null: the behaviour its team config names (make_behaviour).
  std::function<std::unique_ptr<robot::Behaviour>()> behaviour;
  bool start_unplaced = false;  // RobotBrain::start_unplaced: not told where it was put
};

// A body on the field with no brain: it stands where it is put.
struct StandingBodyDef {
  RobotId id;
  Pose2D pose;
};

// A robot whose commands the caller writes: each tick the script gets the
// robot's inputs (its SensorFrame as a robot reads it) and the tick, and
// returns the outputs to send (frames and walk; the rest is not sent).
struct ScriptedRobotDef {
  RobotId id;
  Pose2D pose;
  std::function<robot::RobotOutputs(const robot::RobotInputs& in, int64_t tick)> script;
};

struct SessionDef {
  worldsim::WorldDef world;
  worldsim::CameraMode camera = worldsim::CameraMode::kBlobs;
  worldsim::ImageCameraDef image_camera;
  std::shared_ptr<const robot::vision::ColourTable> colour_table;  // image mode
  // The robots' distance curve, as the robot process loads it
  // (load_robot_distance, robot/perception/robots/robot_distance_file.h).
  // Required: the default is a placeholder, not the robots' curve.
  robot::RobotDistanceFit robot_distance;
  std::vector<SessionRobotDef> robots;  // distinct ids
  std::vector<ScriptedRobotDef> scripted;  // ids distinct from every other
  std::vector<StandingBodyDef> standing;  // ids distinct from each other and the robots'
  Vec2 ball_m;                          // where the ball is put before tick 0
};

class Session {
 public:
  // The GameState robot `id` is told at `tick`.
  using GameOf = std::function<GameState(RobotId id, int64_t tick)>;

  explicit Session(SessionDef def);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // One tick: every present robot's frame, its cycle (or its script), the
  // world's step from world().tick() to the next. A frame or command the
  // robot's part refuses is an error (the set piece is then not what it
  // claims).
  Status step(const GameOf& game_of);

  worldsim::World& world();
  const worldsim::World& world() const;
  // The present robot's inputs and outputs of the last step (null: not present).
  const robot::RobotInputs* inputs(int wire_id) const;
  const robot::RobotOutputs* outputs(int wire_id) const;
  robot::RobotBrain* brain(int wire_id);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace legged::engine
