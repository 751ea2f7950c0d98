// Running robot brains against the world in ONE process (DESIGN section 3:
// for evaluation tools and fast tests; matches always use separate
// processes over DDS). These are the same conversions the DDS adapters make
// (worldsim/app/msg_convert, robot/app/robot_msg), without the wire:
//
//   worldsim::scene_of(world) (worldsim/camera/world_scene.h) -> the scene
//   robot_inputs(...)      -> one robot's RobotInputs (blob camera, sensors)
//   body_command(outputs)  -> the world's RobotCommand for that robot
#pragma once

#include "common/core/game_state.h"
#include "robot/core/robot_brain.h"
#include "worldsim/camera/blob_camera.h"
#include "worldsim/physics/world.h"

namespace legged::sim {

robot::RobotInputs robot_inputs(const worldsim::World& world, const worldsim::BlobCamera& camera,
                                const worldsim::Scene& scene, int wire_id, const GameState& game);

// The whole answer of a brain: leg frames, walk as body velocity, head.
worldsim::RobotCommand body_command(const robot::RobotOutputs& out);
// A scripted walk with the head of `last_frame` (no leg frames).
worldsim::RobotCommand body_command(const robot::WalkCommand& walk, const robot::JointAngles& last_frame);

}  // namespace legged::sim
