// `legged view-frame` (contract in view_frame_command.h).
#include "launch/frame/view_frame_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "common/cli/cli_support.h"
#include "common/core/rng.h"
#include "launch/command_configs.h"
#include "robot/perception/figure/frame_figure.h"
#include "robot/perception/perceive.h"
#include "robot/vision/default_colour_table.h"
#include "robot/vision/frame_vision.h"
#include "tools/frames/scene_sampler.h"
#include "worldsim/camera/image_camera.h"

namespace legged::launch {

namespace {

constexpr uint64_t kViewStreamBase = 0x0F7A3E00ULL;  // tools/frames/render_set.cpp's

void print_percept(const char* what, const robot::ObjectPercept& p) {
  if (!p.seen) return;
  std::printf("  %-22s %5.2f m  bearing %6.1f deg  confidence %4.0f\n", what, p.distance_m,
              p.bearing_rad * 180.0 / kPi, p.confidence);
}

}  // namespace

void add_view_frame_options(CLI::App& sub, ViewFrameOptions& o) {
  sub.description(
      "one frame of what a robot sees, like the seed's Figure 7: camera image, classified image and\n"
      "recognised objects side by side as a PNG. The view is frame --frame of seed --seed of the\n"
      "labelled-frame sampler (render_frames and vision-eval use the same views)");
  sub.add_option("--seed", o.seed, "view seed")->capture_default_str();
  sub.add_option("--frame", o.frame, "view number")->check(CLI::Range(0, 100000000))->capture_default_str();
  sub.add_option("--lighting", o.lighting, "lighting level")->check(CLI::Range(0.05, 2.0))->capture_default_str();
  sub.add_option("--noise", o.noise, "sensor noise sigma")->check(CLI::Range(0.0, 50.0))->capture_default_str();
  sub.add_option("--scale", o.scale, "output pixels per camera pixel")->check(CLI::Range(1, 16))->capture_default_str();
  sub.add_option("--out", o.out_dir, "directory for the PNG (created if missing)")->capture_default_str();
  sub.add_option("--colour-table", o.colour_table, "colour table (default: the build's default table)");
  add_config_dir_option(sub, &o.config_dir);
}

int run_view_frame(ViewFrameOptions o) {
  auto configs = load_command_configs("view-frame", o.config_dir);
  if (!configs) return cli::fail(configs.status());
  const FieldModel& field = configs->field;
  const RobotModel& model = configs->robot;
  auto table = robot::vision::load_colour_table(o.colour_table.empty() ? robot::vision::default_colour_table_path()
                                                                       : o.colour_table);
  if (!table) return cli::fail("--colour-table: " + table.status().message());
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (!std::filesystem::is_directory(o.out_dir)) return cli::fail("--out: " + o.out_dir + ": cannot create the directory");

  RngStream rng(o.seed, kViewStreamBase + static_cast<uint64_t>(o.frame));
  const tools::SampledView view = tools::sample_view(field, model, &rng);
  worldsim::ImageCameraDef def;
  def.width_px = model.camera.width_px;
  def.height_px = model.camera.height_px;
  def.lighting = o.lighting;
  def.noise_sigma = o.noise;
  const worldsim::ImageCamera camera(field, model, def);
  std::vector<worldsim::VisibleObject> objects;
  const worldsim::YuvFrame frame =
      camera.render(view.scene, view.viewer, o.seed, o.frame, view.angular_speed_radps, nullptr, &objects);

  robot::vision::FrameVision vision(*table);
  const robot::vision::YuvImageView image{frame.yuv.data(), frame.width, frame.height};
  const BlobList& blobs = vision.process(image);
  const worldsim::SceneRobot& me = view.scene.robots[view.viewer];
  robot::JointAngles head;
  head.head_tilt_rad = me.head_tilt_rad;
  head.head_pan_rad = me.head_pan_rad;
  const robot::Percepts percepts = robot::perceive(blobs, head, model, field, configs->robot_distance);

  robot::figure::FrameFigureInput in{frame.width, frame.height, image, vision.labels(), &blobs, &percepts};
  char name[96];
  std::snprintf(name, sizeof name, "/view-seed%llu-frame%d.png", static_cast<unsigned long long>(o.seed), o.frame);
  const std::string path = o.out_dir + name;
  if (Status s = robot::figure::write_png_rgb(path, robot::figure::frame_figure(in, o.scale)); !s.ok()) {
    return cli::fail(s, cli::kExitFailed);
  }
  std::printf("view-frame: %s (robot %s at %.2f, %.2f, heading %.0f deg; head tilt %.0f, pan %.0f deg)\n",
              path.c_str(), me.id.name().c_str(), me.pose.x_m, me.pose.y_m, me.pose.heading_rad * 180.0 / kPi,
              me.head_tilt_rad * 180.0 / kPi, me.head_pan_rad * 180.0 / kPi);
  std::printf("in view (truth):");
  for (const auto& v : objects) {
    if (v.object != 0) std::printf(" %s/%s:%d", worldsim::object_name(v.object).c_str(), colour_class_name(v.colour),
                                   v.pixel_count);
  }
  std::printf("\nrecognised (%zu blobs):\n", blobs.size());
  print_percept("ball", percepts.ball);
  print_percept("yellow goal", percepts.yellow_goal);
  print_percept("blue goal", percepts.blue_goal);
  for (const auto& b : percepts.beacons) {
    print_percept(("beacon " + field.beacons()[b.beacon_index].name).c_str(), b.object);
  }
  return cli::kExitOk;
}

}  // namespace legged::launch
