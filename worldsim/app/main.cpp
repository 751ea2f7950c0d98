// worldsim: the simulated field, bodies and cameras of a match, over DDS.
#include <CLI/CLI.hpp>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/dds/dds_context.h"
#include "worldsim/app/world_node.h"

int main(int argc, char** argv) {
  legged::worldsim::WorldNodeOptions o;
  CLI::App app{
      "worldsim: the Box2D field of a legged-league match and the clock master of its lockstep.\n"
      "It publishes WorldTruth and each robot's SensorFrame, steps the world when every robot\n"
      "has answered, and obeys the referee's WorldControl. Usually started by `legged match`.",
      "worldsim"};
  legged::dds::add_process_options(app, o);
  app.add_option("--camera", o.camera_mode,
                 "camera mode: image (each robot's YUV image; it runs the whole onboard vision) or\n"
                 "blobs (synthesised blobs, the fast mode)")
      ->check(CLI::IsMember({"image", "blobs"}))
      ->capture_default_str();
  app.add_option("--lighting", o.image_camera.lighting, "image mode: lighting level (1.0 = the colour table's training light)")
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  app.add_option("--image-noise", o.image_camera.noise_sigma, "image mode: sensor noise sigma per Y/U/V channel")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  app.add_flag("--realtime", o.realtime, "pace ticks at 40 ms of wall time");
  app.add_option("--robots", o.robots, "robots taking part (wire ids 0..N-1)")
      ->check(CLI::Range(1, 6))
      ->capture_default_str();
  app.add_option("--tick-timeout-ms", o.tick_timeout_ms, "longest wait for a robot's command")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  app.add_option("--start-timeout-s", o.start_timeout_s, "longest wait for every process to appear")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--timing-out", o.timing_out, "write per-tick timing (world, waiting) as JSON here");
  std::string legs = "on";
  app.add_option("--legs", legs,
                 "on: bodies are moved by the robots' leg joint frames (PWalk); off: bodies follow the walk\n"
                 "request's velocities directly (for teams with walk.motion: thin)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--journal", o.journal_path,
                 "append one record per tick to this journal (write-ahead: flushed before the next tick's\n"
                 "outputs), from which --resume rebuilds the world");
  app.add_flag("--resume", o.resume,
               "rebuild the world by replaying --journal's records and go on at the tick after the last one\n"
               "(the peers are mid-match: no start handshake); a journal of another match is refused");
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (o.resume && o.journal_path.empty()) return legged::cli::fail("--resume: needs --journal FILE");
  if (auto s = legged::dds::resolve_process_options(o); !s.ok()) return legged::cli::fail(s);
  if (auto s = legged::dds::configure_process_security(o, legged::dds::SecurityIdentity::world()); !s.ok())
    return legged::cli::fail(s);
  o.legs = legs == "on";
  return legged::worldsim::run_world_node(o);
}
