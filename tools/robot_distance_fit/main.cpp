// robot_distance_fit: fits the seed's robot distance curve
// visualDist = A [ln(B / avgPixels)]^C to robots rendered at known
// distances (docs/vision.md, "Robots") and writes the data file the robot
// loads at run time (curve_file.h). Run by hand, in the source root, to
// remake the committed configs/vision/robot_distance.yaml:
//   build/bin/robot_distance_fit --out configs/vision/robot_distance.yaml
// Exit 0, 1 when the fit fails or the file cannot be written, 2 for bad
// options or inputs.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "common/config/robot_model.h"
#include "common/field/field_model.h"
#include "robot/vision/default_colour_table.h"
#include "tools/robot_distance_fit/curve_file.h"

int main(int argc, char** argv) {
  legged::tools::FitCommand command;
  legged::tools::RobotSampleParams& p = command.params;
  std::string& out_path = command.out;
  std::string& table_path = command.colour_table;
  std::string& config_override = command.config_dir;
  bool json = false;
  CLI::App app{
      "robot_distance_fit: render one robot at a time at known distances in front of a viewer (image\n"
      "camera, seeded), classify with a colour table, measure the Robot Recognition Algorithm's\n"
      "average uniform patch size and least-squares fit visualDist = A [ln(B / avgPixels)]^C\n"
      "(seed report 4.3.2). Writes the curve file the robot loads (--out; the robot's is\n"
      "configs/vision/robot_distance.yaml).",
      "robot_distance_fit"};
  app.add_option("--out", out_path, "curve file (YAML) to write")->required();
  app.add_option("--colour-table", table_path, "colour table (.lct); default: the build's default table");
  app.add_option("--samples", p.count, "samples to render")->check(CLI::Range(3, 1000000))->capture_default_str();
  app.add_option("--seed", p.seed, "seed of the placements and the sensor noise")->capture_default_str();
  app.add_option("--min-distance", p.min_centre_m, "nearest robot centre from the camera (m)")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  app.add_option("--max-distance", p.max_centre_m, "farthest robot centre from the camera (m)")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  app.add_option("--noise", p.noise_sigma, "sensor noise sigma per channel")
      ->check(CLI::Range(0.0, 50.0))
      ->capture_default_str();
  app.add_option("--config-dir", config_override, "configs/ directory (field.yaml, robot.yaml)");
  app.add_flag("--json", json, "print a JSON summary as the last line of stdout");
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  if (p.min_centre_m >= p.max_centre_m) {
    return legged::cli::fail("robot_distance_fit: --min-distance: must be below --max-distance");
  }

  const std::string cfg = legged::config_dir(config_override);
  auto field = legged::FieldModel::load(cfg + "/field.yaml");
  if (!field.ok()) return legged::cli::fail(field.status());
  auto model = legged::RobotModel::load(cfg + "/robot.yaml");
  if (!model.ok()) return legged::cli::fail(model.status());
  auto table = legged::robot::vision::load_colour_table(
      table_path.empty() ? legged::robot::vision::default_colour_table_path() : table_path);
  if (!table.ok()) return legged::cli::fail(table.status());

  std::fprintf(stderr, "robot_distance_fit: rendering %d samples...\n", p.count);
  auto fit = legged::tools::fit_robot_distance(field.value(), model.value(), table.value(), p);
  if (!fit.ok()) return legged::cli::fail(fit.status(), legged::cli::kExitFailed);
  const legged::tools::CurveFitResult& r = fit->result;
  const int rendered = fit->rendered;

  const std::string tmp = out_path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << legged::tools::curve_file_text(*fit, command);
    if (!f) return legged::cli::fail("robot_distance_fit: --out: cannot write " + tmp, legged::cli::kExitFailed);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out_path, ec);
  if (ec) return legged::cli::fail("robot_distance_fit: --out: " + out_path + ": " + ec.message(), legged::cli::kExitFailed);

  std::printf("robot_distance_fit: A = %.4f m, B = %.1f px, C = %.4f from %d of %d samples; "
              "relative error RMS %.2f %%, median %.2f %%\n",
              r.fit.a_m, r.fit.b_px, r.fit.c, r.samples, rendered, 100 * r.rms_relative_error,
              100 * r.median_relative_error);
  if (json) {
    nlohmann::json j = {{"a_m", r.fit.a_m},
                        {"b_px", r.fit.b_px},
                        {"c", r.fit.c},
                        {"samples_fitted", r.samples},
                        {"samples_rendered", rendered},
                        {"seed", p.seed},
                        {"rms_relative_error", r.rms_relative_error},
                        {"median_relative_error", r.median_relative_error}};
    std::printf("%s\n", j.dump().c_str());
  }
  return 0;
}
