// Running robot brains against the world in ONE process (DESIGN section 3:
// for evaluation tools and fast tests; matches always use separate
// processes over DDS). These are the same conversions the DDS adapters make
// (worldsim/app/msg_convert, robot/app/robot_msg), without the wire:
//
//   worldsim::scene_of(world) (worldsim/camera/world_scene.h) -> the scene
//   robot_inputs(...)      -> one robot's RobotInputs (camera, sensors)
//   body_command(outputs)  -> the world's RobotCommand for that robot
//
// The camera of the in-process tools, SimCamera, has the world's two modes
// (worldsim/camera/camera_mode.h): blobs (the BlobCamera's) or image (the
// ImageCamera's YUV at the robot model's resolution, noise seeded by the
// world's seed, the robot and the tick; motion blur from the body's turn
// rate). In image mode each brain needs a colour table
// (RobotBrain::set_colour_table; robot/vision/default_colour_table.h).
#pragma once

#include <memory>

#include "common/core/game_state.h"
#include "robot/core/robot_brain.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/camera/camera_mode.h"
#include "worldsim/camera/image_camera.h"
#include "worldsim/physics/world.h"

namespace legged::sim {

// The world an evaluation harness plays in: the field, the robot model, the
// seed, and bodies moved by their legs (the real thing, whatever the
// physics default).
inline worldsim::WorldDef evaluation_world(const FieldModel& field, const RobotModel& robot, uint64_t seed) {
  worldsim::WorldDef def;
  def.field = field;
  def.robot = robot;
  def.seed = seed;
  def.physics.legs_move_bodies = true;
  return def;
}

robot::RobotInputs robot_inputs(const worldsim::World& world, const worldsim::BlobCamera& camera,
                                const worldsim::Scene& scene, int wire_id, const GameState& game);

class SimCamera {
 public:
  // field and model must outlive the camera.
  SimCamera(const FieldModel& field, const RobotModel& model, worldsim::CameraMode mode,
            const worldsim::ImageCameraDef& image_def = worldsim::ImageCameraDef());

  worldsim::CameraMode mode() const { return mode_; }
  // Sets in->blobs (blob mode) or in->image (image mode) for robot wire_id.
  void fill(const worldsim::World& world, const worldsim::Scene& scene, int wire_id, robot::RobotInputs* in) const;

 private:
  worldsim::CameraMode mode_;
  worldsim::BlobCamera blobs_;
  std::unique_ptr<worldsim::ImageCamera> image_;  // image mode only
};

// As above, with the camera of either mode.
robot::RobotInputs robot_inputs(const worldsim::World& world, const SimCamera& camera, const worldsim::Scene& scene,
                                int wire_id, const GameState& game);

// The whole answer of a brain: leg frames (what a world with legs on
// moves the body by), walk as body velocity (read with legs off), head.
worldsim::RobotCommand body_command(const robot::RobotOutputs& out);
// A scripted walk with the head of `last_frame` (no leg frames): it moves
// a body only in a world with PhysicsDef::legs_move_bodies off; with legs
// on (the default) the body stands.
worldsim::RobotCommand body_command(const robot::WalkCommand& walk, const robot::JointAngles& last_frame);

}  // namespace legged::sim
