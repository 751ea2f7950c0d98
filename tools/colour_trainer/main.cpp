// colour_trainer: labelled frames -> colour table (docs/vision.md).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>

#include "common/cli/cli_support.h"
#include "tools/colour_trainer/trainer.h"
#include "tools/frames/frame_set.h"

int main(int argc, char** argv) {
  using legged::ColourClass;
  using legged::kColourClassCount;
  legged::tools::TrainerParams params;
  std::vector<std::string> dirs;
  std::string out;
  bool json = false, no_negative = false;
  CLI::App app{
      "colour_trainer: learn the onboard colour table from labelled frames (render_frames' format).\n"
      "Per Y plane (the seed's 14) and colour class: convex hull in UV of the class's pixels after\n"
      "dropping the farthest --outlier-fraction from their median, grown by --margin; cells where\n"
      "polygons of different classes overlap are dropped. Writes the table (versioned, CRC-checked)\n"
      "and reports per-class pixel accuracy on the training frames.",
      "colour_trainer"};
  app.add_option("--frames", dirs, "frame set directory (repeatable)")->required();
  app.add_option("--out", out, "colour table file to write (.lct)")->required();
  app.add_option("--outlier-fraction", params.outlier_fraction, "fraction of a class's pixels dropped as outliers")
      ->check(CLI::Range(0.0, 0.49))
      ->capture_default_str();
  app.add_option("--margin", params.margin, "polygon growth in UV units")
      ->check(CLI::Range(0.0, 32.0))
      ->capture_default_str();
  app.add_option("--min-pixels", params.min_pixels, "fewest pixels of a class in a plane to get a polygon")
      ->check(CLI::Range(1, 1000000000))
      ->capture_default_str();
  app.add_flag("--no-negative", no_negative, "keep cells where unclassified training pixels dominate");
  int grown_negative_margin = 0;
  app.add_option("--grow-negative-margin", grown_negative_margin,
                 "with --grow-light: the grown table's negative evidence reaches this many UV cells around each "
                 "background pixel")
      ->check(CLI::Range(0, 16));
  legged::tools::LightGrowth growth;
  app.add_option("--grow-light", growth.factors,
                 "also train each pixel as under these dimmer lights (factors in (0,1), e.g. 0.8,0.6,0.45,0.3), "
                 "chroma anywhere between scaled and kept (trainer.h)")
      ->delimiter(',');
  app.add_flag("--json", json, "print a JSON summary as the last line of stdout");
  if (auto code = legged::cli::parse(app, argc, argv)) return *code;
  params.negative_evidence = !no_negative;
  if (const std::string problem = legged::tools::light_growth_problem(growth); !problem.empty()) {
    return legged::cli::fail("colour_trainer: --grow-light: " + problem);
  }

  std::vector<legged::tools::FrameSet> sets;
  for (const std::string& d : dirs) {
    auto set = legged::tools::read_frame_set(d);
    if (!set.ok()) return legged::cli::fail(set.status());
    if (set.value().frames.empty()) return legged::cli::fail(d + ": the frame set holds no frames");
    sets.push_back(std::move(set.value()));
  }
  legged::tools::TrainingPixels pixels(params.plane_boundaries);
  for (const auto& set : sets) {
    for (const auto& f : set.frames) pixels.add(f.yuv.data(), f.labels.data(), f.labels.size());
  }
  legged::tools::TrainReport report;
  auto table = legged::tools::train_colour_table(pixels, params, &report);
  if (!table.ok()) return legged::cli::fail(table.status());
  if (!growth.factors.empty()) {
    legged::tools::TrainingPixels grown_pixels(params.plane_boundaries);
    for (const auto& set : sets) {
      for (const auto& f : set.frames) {
        legged::tools::add_with_light_growth(&grown_pixels, f.yuv.data(), f.labels.data(), f.labels.size(), growth);
      }
    }
    legged::tools::TrainerParams grown_params = params;
    grown_params.negative_margin = grown_negative_margin;
    auto grown = legged::tools::train_colour_table(grown_pixels, grown_params, &report);
    if (!grown.ok()) return legged::cli::fail(grown.status());
    table = legged::tools::fill_unclassified_cells(table.value(), grown.value());
    if (!table.ok()) return legged::cli::fail(table.status());
  }
  if (auto s = table.value().save(out); !s.ok()) return legged::cli::fail(s, legged::cli::kExitFailed);

  legged::tools::Accuracy all;
  std::map<double, legged::tools::Accuracy> by_light;
  for (const auto& set : sets) {
    for (const auto& f : set.frames) {
      const auto a = legged::tools::score_image(table.value(), f.yuv.data(), f.labels.data(), set.width, set.height);
      all.add(a);
      by_light[f.lighting].add(a);
    }
  }
  std::printf("colour_trainer: %llu pixels, %d polygons, %llu cells classified, %llu dropped (overlap), %llu "
              "cleared (background)\n",
              static_cast<unsigned long long>(pixels.pixel_count()), report.polygons,
              static_cast<unsigned long long>(report.cells_classified),
              static_cast<unsigned long long>(report.cells_dropped_overlap),
              static_cast<unsigned long long>(report.cells_cleared_negative));
  std::printf("wrote %s\n", out.c_str());
  std::printf("training-set accuracy per class:\n");
  nlohmann::json per_class = nlohmann::json::object();
  for (int c = 0; c < kColourClassCount; ++c) {
    const auto cc = static_cast<ColourClass>(c);
    std::printf("  %-13s %9llu px  %6.2f %%\n", legged::colour_class_name(cc),
                static_cast<unsigned long long>(all.total[c]), 100.0 * all.of_class(cc));
    per_class[legged::colour_class_name(cc)] = {{"pixels", all.total[c]}, {"accuracy", all.of_class(cc)}};
  }
  nlohmann::json per_light = nlohmann::json::object();
  for (const auto& [l, a] : by_light) {
    std::printf("  lighting %.2f: %6.2f %% of all pixels, %6.2f %% of coloured pixels\n", l, 100.0 * a.overall(),
                100.0 * a.of_colours());
    char key[16];
    std::snprintf(key, sizeof key, "%.2f", l);
    per_light[key] = {{"accuracy", a.overall()}, {"colour_accuracy", a.of_colours()}};
  }
  std::printf("  overall: %6.2f %%\n", 100.0 * all.overall());
  if (json) {
    nlohmann::json j = {{"table", out},
                        {"pixels", pixels.pixel_count()},
                        {"polygons", report.polygons},
                        {"cells_classified", report.cells_classified},
                        {"cells_dropped_overlap", report.cells_dropped_overlap},
                        {"cells_cleared_negative", report.cells_cleared_negative},
                        {"accuracy", all.overall()},
                        {"colour_accuracy", all.of_colours()},
                        {"per_class", per_class},
                        {"per_lighting", per_light}};
    std::printf("%s\n", j.dump().c_str());
  }
  return 0;
}
