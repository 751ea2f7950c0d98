// The worldsim process: the clock master of a match (DESIGN section 4;
// docs/architecture.md, the lockstep tick).
//
// Each tick t it publishes WorldTruth(t) and every robot's SensorFrame(t),
// waits (bounded by --tick-timeout-ms) for each robot's ActuatorCommand(t)
// — a late or dead robot stands still, and from its first miss it is
// absent: not waited for until it answers again — and for the referee's
// controls through its TICK_DONE(t) (bounded by --peer-timeout-s; while it
// waits longer than 100 ms it publishes WorldTruth(t) again every 100 ms,
// for a referee that restarted), journals what it collected (--journal),
// applies the controls and steps the physics to t+1
// (worldsim/journal/tick_inputs.h's apply_tick). A robot's hello (tick -1)
// mid-match comes from a restarted robot: it gets its SensorFrame of the
// current tick again at once. With --realtime the ticks are paced at 40 ms
// of wall time; nothing else changes. It stops on CONTROL_END, on
// SIGINT/SIGTERM, or when the referee stays silent.
//
// --journal FILE --resume: rebuilds the world by replaying FILE
// (worldsim/journal/world_journal.h) and goes on at the tick after its last
// record without the start handshake: the peers are waiting there, so it
// publishes that tick's WorldTruth and SensorFrames and sends them again
// every 100 ms until the referee's TICK_DONE and the robots' commands come.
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
  int start_timeout_s = 60;       // wait for every process to be discovered
  int robots = 6;                 // robots expected (wire ids 0..robots-1)
  std::string timing_out;         // write per-tick timing JSON here at the end
  bool legs = true;               // PhysicsDef::legs_move_bodies (--legs on|off)
  std::string journal_path;       // --journal: append one record per tick (write-ahead)
  bool resume = false;            // --resume: rebuild from journal_path and go on
};

// Runs the world until the match ends. Returns a process exit code:
// 0 ended by the referee or a signal, 1 failed run, 2 bad input (a journal
// that cannot be read or belongs to another match: "error: --resume: ...").
int run_world_node(const WorldNodeOptions& options);

}  // namespace legged::worldsim
