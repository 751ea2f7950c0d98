// `legged vision-eval` (contract in vision_eval_command.h).
#include "launch/eval/vision_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

#include "common/cli/cli_support.h"
#include "launch/command_configs.h"
#include "common/core/statistics.h"
#include "launch/eval/target_sheet.h"
#include "launch/eval/vision_eval.h"
#include "robot/vision/default_colour_table.h"

namespace legged::launch {

namespace {

constexpr uint64_t kDefaultTableTrainingSeed = 2000;  // tools/CMakeLists.txt

const eval::LevelResult* level_at(const std::vector<eval::LevelResult>& r, double lighting) {
  for (const auto& l : r) {
    if (std::abs(l.lighting - lighting) < 1e-9) return &l;
  }
  return nullptr;
}

// The targets at each stated lighting level that was evaluated (the seed's
// graceful degradation, section 3.1: a table trained at full light still
// sees in poorer light), and at every level: no beacon or goal misidentified.
TargetSheet vision_targets(const std::vector<eval::LevelResult>& results) {
  TargetSheet sheet;
  auto add = [&](std::string key, std::optional<double> value, TargetBound bound, double limit,
                 TargetUnit unit = TargetUnit::kFraction) {
    sheet.add({std::move(key), value, bound, limit, 0.0, unit, ""});
  };
  if (const auto* full = level_at(results, 1.0)) {
    add("pixel_accuracy_full_light", full->pixel_accuracy(), TargetBound::kAtLeast, 0.97);
    add("ball_recall_full_light", full->ball_recall(), TargetBound::kAtLeast, 0.95);
    add("false_balls_per_frame_full_light", full->false_balls_per_frame(), TargetBound::kAtMost, 0.01);
    add("beacon_distance_error_full_light", median(full->beacon_rel_errors), TargetBound::kAtMost, 0.10);
  }
  if (const auto* dim = level_at(results, 0.7)) add("pixel_accuracy_70pct_light", dim->pixel_accuracy(), TargetBound::kAtLeast, 0.90);
  if (const auto* dim = level_at(results, 0.55)) {
    add("pixel_accuracy_55pct_light", dim->pixel_accuracy(), TargetBound::kAtLeast, 0.90);
    add("ball_recall_55pct_light", dim->ball_recall(), TargetBound::kAtLeast, 0.95);
    add("beacon_frames_recognised_55pct_light", dim->beacon_frame_recall(), TargetBound::kAtLeast, 0.80);
  }
  if (const auto* dark = level_at(results, 0.4)) {
    add("ball_recall_40pct_light", dark->ball_recall(), TargetBound::kAtLeast, 0.80);
    add("false_balls_per_frame_40pct_light", dark->false_balls_per_frame(), TargetBound::kAtMost, 0.02);
  }
  for (const auto& l : results) {
    char key[64];
    std::snprintf(key, sizeof key, "beacons_and_goals_misidentified_%.0fpct_light", 100.0 * l.lighting);
    add(key, static_cast<double>(l.beacons_misidentified + l.goals_wrong_colour), TargetBound::kAtMost, 0.0,
        TargetUnit::kCount);
  }
  return sheet;
}

void progress(int level, int frames_done) {
  std::fprintf(stderr, "vision-eval: lighting level %d: %d frames\n", level + 1, frames_done);
}

std::string pct(double v) {
  if (v < 0) return "   -   ";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%6.2f%%", 100.0 * v);
  return buf;
}

}  // namespace

void add_vision_eval_options(CLI::App& sub, VisionEvalOptions& o) {
  sub.description(
      "evaluate the onboard vision (colour table, blobs, recognition) on held-out images rendered with\n"
      "a seed the default table was not trained on, at full, 70 % and 40 % light: per-class pixel\n"
      "accuracy, ball recall and precision (ball in view within 1.5 m), false balls per frame without\n"
      "the ball in view, and the median relative distance error of ball, beacons and goals");
  sub.add_option("--seed", o.seed, "seed of the held-out views and noise (the default table is trained on 2000)")
      ->capture_default_str();
  sub.add_option("--frames", o.frames, "frames per lighting level")->check(CLI::Range(1, 100000))->capture_default_str();
  sub.add_option("--lighting", o.lighting, "lighting levels (1.0 = the training light)")
      ->delimiter(',')
      ->check(CLI::Range(0.05, 2.0))
      ->capture_default_str();
  sub.add_option("--noise", o.noise, "sensor noise sigma per Y/U/V channel")->check(CLI::Range(0.0, 50.0))->capture_default_str();
  sub.add_option("--hall-seed", o.hall_seed,
                 "layout of the hall behind the walls (the default table is trained in hall 2000; another seed is a "
                 "hall it never saw)")
      ->capture_default_str();
  sub.add_option("--light-warmth", o.light_warmth,
                 "the light's colour against the training light: red scaled by 1 + W and blue by 1 - W "
                 "(> 0 warmer, < 0 whiter)")
      ->check(CLI::Range(-0.5, 0.5))
      ->capture_default_str();
  sub.add_option("--colour-table", o.colour_table, "colour table to evaluate (default: the build's default table)");
  add_config_dir_option(sub, &o.config_dir);
  add_report_options(sub, &o.report);
  sub.add_flag("--confusion", o.confusion, "print each level's misclassified pixels: true class, classified as, count");
}

int run_vision_eval(VisionEvalOptions o) {
  auto configs = load_command_configs("vision-eval", o.config_dir);
  if (!configs) return cli::fail(configs.status());
  const std::string table_path = o.colour_table.empty() ? robot::vision::default_colour_table_path() : o.colour_table;
  auto table = robot::vision::load_colour_table(table_path);
  if (!table) return cli::fail("--colour-table: " + table.status().message());
  const bool held_out = !(o.colour_table.empty() && o.seed == kDefaultTableTrainingSeed);
  if (!held_out) std::printf("warning: seed %llu is the default table's training seed: these images are not held out\n",
                             static_cast<unsigned long long>(o.seed));

  eval::VisionEvalParams params;
  params.seed = o.seed;
  params.frames_per_level = o.frames;
  params.lighting = o.lighting;
  params.noise_sigma = o.noise;
  params.hall_seed = o.hall_seed;
  params.light_warmth = o.light_warmth;
  const auto results = eval::run_vision_eval(configs->field, configs->robot, *table, configs->robot_distance, params, progress);

  std::printf("vision-eval: %d frames per level, seed %llu, %dx%d, noise %.1f, hall %llu, light warmth %+.2f, table %s\n",
              o.frames, static_cast<unsigned long long>(o.seed), configs->robot.camera.width_px, configs->robot.camera.height_px,
              o.noise, static_cast<unsigned long long>(o.hall_seed), o.light_warmth, table_path.c_str());
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& r : results) {
    std::printf("\nlighting %.2f\n  pixel accuracy %s\n ", r.lighting, pct(r.pixel_accuracy()).c_str());
    nlohmann::json classes = nlohmann::json::object();
    for (int c = 0; c < kColourClassCount; ++c) {
      const double a = r.class_accuracy(static_cast<ColourClass>(c));
      std::printf(" %s %s", colour_class_name(static_cast<ColourClass>(c)), pct(a).c_str());
      if (a >= 0) classes[colour_class_name(static_cast<ColourClass>(c))] = a;
    }
    const double ball_err = median(r.ball_rel_errors).value_or(-1.0), beacon_err = median(r.beacon_rel_errors).value_or(-1.0),
                 goal_err = median(r.goal_rel_errors).value_or(-1.0);
    std::printf("\n  ball: recall %s of %d frames with the ball in view within %.1f m, precision %s of %d "
                "detections\n",
                pct(r.ball_recall()).c_str(), r.ball_positive_frames, eval::kBallRangeM, pct(r.ball_precision()).c_str(),
                r.ball_detections);
    std::printf("  false balls: %d of %d frames without the ball in view (%s)\n", r.false_ball_frames,
                r.no_ball_frames, pct(r.false_balls_per_frame()).c_str());
    std::printf("  median relative distance error: ball %s (n=%zu), beacons %s (n=%zu, %d misidentified), "
                "goals %s (n=%zu, %d not in view)\n",
                pct(ball_err).c_str(), r.ball_rel_errors.size(), pct(beacon_err).c_str(), r.beacon_rel_errors.size(),
                r.beacons_misidentified, pct(goal_err).c_str(), r.goal_rel_errors.size(), r.goals_wrong_colour);
    std::printf("  beacons: recognised in %s of %d frames showing one (both bands, %d+ pixels each)\n",
                pct(r.beacon_frame_recall()).c_str(), r.beacon_frames, eval::kMinBeaconBandPixels);
    const double robot_err = median(r.robot_rel_errors).value_or(-1.0);
    if (!r.beacon_signed_rel_errors.empty()) {
      std::printf("  beacon distance bias (median signed error, + = long): %+.2f%%\n",
                  100 * median(r.beacon_signed_rel_errors).value_or(-1.0));
    }
    std::printf("  robots: recall %s of %d team views within %.1f m, precision %s of %d reports, median relative "
                "distance error %s (n=%zu)\n",
                pct(r.robot_recall()).c_str(), r.robot_positive, eval::kRobotRangeM, pct(r.robot_precision()).c_str(),
                r.robot_reports, pct(robot_err).c_str(), r.robot_rel_errors.size());
    nlohmann::json confusion = nlohmann::json::object();
    for (int t = 0; t < kColourClassCount; ++t) {
      nlohmann::json row = nlohmann::json::object();
      for (int c = 0; c < kColourClassCount; ++c) {
        if (c != t && r.confusion[t][c] > 0) row[colour_class_name(static_cast<ColourClass>(c))] = r.confusion[t][c];
      }
      if (!row.empty()) confusion[colour_class_name(static_cast<ColourClass>(t))] = row;
    }
    if (o.confusion) {
      std::printf("  misclassified pixels (true class: classified as, count):\n");
      for (const auto& [truth, row] : confusion.items()) {
        std::printf("    %-13s", truth.c_str());
        for (const auto& [as, n] : row.items()) std::printf(" %s %lld", as.c_str(), n.get<long long>());
        std::printf("\n");
      }
    }
    levels.push_back({{"lighting", r.lighting},
                      {"frames", r.frames},
                      {"pixel_accuracy", r.pixel_accuracy()},
                      {"class_accuracy", classes},
                      {"confusion", confusion},
                      {"ball_recall", r.ball_recall()},
                      {"ball_positive_frames", r.ball_positive_frames},
                      {"ball_precision", r.ball_precision()},
                      {"ball_detections", r.ball_detections},
                      {"false_balls_per_frame", r.false_balls_per_frame()},
                      {"no_ball_frames", r.no_ball_frames},
                      {"median_rel_error",
                       {{"ball", ball_err}, {"beacon", beacon_err}, {"goal", goal_err}, {"robot", robot_err}}},
                      {"beacon_median_signed_rel_error",
                       r.beacon_signed_rel_errors.empty() ? nlohmann::json() : nlohmann::json(*median(r.beacon_signed_rel_errors))},
                      {"robot_recall", r.robot_recall()},
                      {"robot_positive", r.robot_positive},
                      {"robot_precision", r.robot_precision()},
                      {"robot_reports", r.robot_reports},
                      {"beacon_frame_recall", r.beacon_frame_recall()},
                      {"beacon_frames", r.beacon_frames},
                      {"beacons_misidentified", r.beacons_misidentified},
                      {"goals_wrong_colour", r.goals_wrong_colour}});
  }

  const TargetSheet targets = vision_targets(results);
  std::printf("\n");
  targets.print(stdout, "the targets are stated at lighting levels 1.0, 0.7, 0.55 and 0.4");
  nlohmann::json j{{"seed", o.seed},         {"frames_per_level", o.frames}, {"colour_table", table_path},
                   {"held_out", held_out},   {"noise_sigma", o.noise},       {"hall_seed", o.hall_seed},
                   {"light_warmth", o.light_warmth}, {"levels", levels}};
  return finish_report(targets, std::move(j), o.report);
}

}  // namespace legged::launch
