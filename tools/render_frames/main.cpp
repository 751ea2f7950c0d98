// render_frames: a labelled image set from the image camera (docs/vision.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <sstream>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "tools/frames/render_set.h"

namespace {

legged::Expected<std::vector<double>> parse_lighting(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      return legged::Status::Error("render_frames: --lighting: not a number: \"" + item + "\"");
    }
  }
  if (out.empty()) return legged::Status::Error("render_frames: --lighting: empty list");
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  legged::tools::RenderSetParams p;
  std::string dir, lighting = "1.0", config_override;
  bool json = false;
  CLI::App app{
      "render_frames: render labelled camera frames from random but plausible robot poses, head angles\n"
      "and ball positions (seeded), through the image camera, at the given lighting levels. Writes\n"
      "DIR/index.json and per frame frame_NNNN.yuv (Y,U,V bytes per pixel) and frame_NNNN.labels\n"
      "(one colour class byte per pixel); see docs/vision.md.",
      "render_frames"};
  app.add_option("--dump-frames,--out", dir, "directory to write the frame set into")->required();
  app.add_option("--frames,-n", p.frames, "number of frames")->check(CLI::Range(0, 1000000))->capture_default_str();
  app.add_option("--seed", p.seed, "seed of poses and sensor noise")->capture_default_str();
  app.add_option("--lighting", lighting, "comma-separated lighting levels; frame i uses level i mod count")
      ->capture_default_str();
  app.add_option("--width", p.width_px, "image width (88, 176 or 44)")->capture_default_str();
  app.add_option("--height", p.height_px, "image height (60, 120 or 30)")->capture_default_str();
  app.add_option("--noise", p.noise_sigma, "sensor noise sigma per channel")->capture_default_str();
  app.add_option("--max-angular-speed", p.max_angular_speed_radps,
                 "camera angular speed drawn uniformly in [0, this] rad/s (motion blur)")
      ->capture_default_str();
  app.add_option("--config-dir", config_override, "configs/ directory (field.yaml, robot.yaml)");
  app.add_flag("--json", json, "print a JSON summary as the last line of stdout");
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;

  auto levels = parse_lighting(lighting);
  if (!levels.ok()) return legged::cli::fail(levels.status());
  p.lighting = levels.value();
  const std::string cfg = legged::config_dir(config_override);
  auto field = legged::FieldModel::load(cfg + "/field.yaml");
  if (!field.ok()) return legged::cli::fail(field.status());
  auto model = legged::RobotModel::load(cfg + "/robot.yaml");
  if (!model.ok()) return legged::cli::fail(model.status());

  auto set = legged::tools::render_frame_set(field.value(), model.value(), p);
  if (!set.ok()) return legged::cli::fail(set.status());
  if (auto s = legged::tools::write_frame_set(dir, set.value()); !s.ok()) {
    return legged::cli::fail(s, legged::cli::kExitFailed);
  }
  std::printf("render_frames: %d frames of %dx%d at %zu lighting level(s) into %s\n", p.frames, p.width_px,
              p.height_px, p.lighting.size(), dir.c_str());
  if (json) {
    nlohmann::json j = {{"dir", dir}, {"frames", p.frames}, {"width", p.width_px}, {"height", p.height_px},
                        {"seed", p.seed}, {"lighting", p.lighting}};
    std::printf("%s\n", j.dump().c_str());
  }
  return 0;
}
