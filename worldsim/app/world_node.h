// The worldsim process: the clock master of a match (DESIGN section 4).
//
// Each tick t it publishes WorldTruth(t), waits for the referee's answer
// (the WorldControls it decided at t, ending with TICK_DONE(t)), applies
// them, publishes
// SensorFrame(t) to every robot, waits (bounded) for each robot's
// ActuatorCommand(t) — a late or dead robot stands still and is reported —
// and steps the physics to t+1. With --realtime the ticks are paced at 40 ms
// of wall time; nothing else changes. It stops on CONTROL_END, on
// SIGINT/SIGTERM, or when the referee goes silent.
#pragma once

#include <cstdint>
#include <string>

#include "common/dds/process_options.h"
#include "worldsim/camera/image_camera.h"

namespace legged::worldsim {

struct WorldNodeOptions : dds::ProcessOptions {
  std::string camera_mode = "image";  // image (YUV per robot, the default) or blobs (fast)
  ImageCameraDef image_camera;         // image mode: lighting, noise, blur (resolution: robot.yaml)
  bool realtime = false;
  int tick_timeout_ms = 2000;     // wait for one robot's command
  int referee_timeout_ms = 10000; // wait for GameState(t)
  int start_timeout_s = 60;       // wait for every process to be discovered
  int robots = 6;                 // robots expected (wire ids 0..robots-1)
  std::string timing_out;         // write per-tick timing JSON here at the end
  bool legs = true;               // PhysicsDef::legs_move_bodies (--legs on|off)
};

// Runs the world until the match ends. Returns a process exit code:
// 0 ended by the referee or a signal, 1 failed run, 2 bad input.
int run_world_node(const WorldNodeOptions& options);

}  // namespace legged::worldsim
