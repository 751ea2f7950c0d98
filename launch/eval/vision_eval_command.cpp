// `legged vision-eval` (contract in vision_eval_command.h).
#include "launch/eval/vision_eval_command.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>

#include "common/cli/cli_support.h"
#include "common/config/config_paths.h"
#include "launch/eval/vision_eval.h"
#include "robot/vision/default_colour_table.h"

namespace legged::launch {

namespace {

constexpr uint64_t kDefaultTableTrainingSeed = 2000;  // tools/CMakeLists.txt

struct Target {
  const char* name;
  double value;
  double limit;
  bool at_least;  // value >= limit; else value <= limit
};

const eval::LevelResult* level_at(const std::vector<eval::LevelResult>& r, double lighting) {
  for (const auto& l : r) {
    if (std::abs(l.lighting - lighting) < 1e-9) return &l;
  }
  return nullptr;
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
  sub.add_option("--colour-table", o.colour_table, "colour table to evaluate (default: the build's default table)");
  sub.add_option("--config-dir", o.config_dir, "configs/ directory (default: the source tree's)");
  sub.add_flag("--json", o.json, "print one JSON object as the last line of stdout");
}

int run_vision_eval(VisionEvalOptions o) {
  o.config_dir = config_dir(o.config_dir);
  auto field = FieldModel::load(o.config_dir + "/field.yaml");
  if (!field) return cli::fail(field.status());
  auto model = RobotModel::load(o.config_dir + "/robot.yaml");
  if (!model) return cli::fail(model.status());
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
  const auto results = eval::run_vision_eval(*field, *model, *table, params, progress);

  std::printf("vision-eval: %d frames per level, seed %llu, %dx%d, noise %.1f, table %s\n", o.frames,
              static_cast<unsigned long long>(o.seed), model->camera.width_px, model->camera.height_px, o.noise,
              table_path.c_str());
  nlohmann::json levels = nlohmann::json::array();
  for (const auto& r : results) {
    std::printf("\nlighting %.2f\n  pixel accuracy %s\n ", r.lighting, pct(r.pixel_accuracy()).c_str());
    nlohmann::json classes = nlohmann::json::object();
    for (int c = 0; c < kColourClassCount; ++c) {
      const double a = r.class_accuracy(static_cast<ColourClass>(c));
      std::printf(" %s %s", colour_class_name(static_cast<ColourClass>(c)), pct(a).c_str());
      if (a >= 0) classes[colour_class_name(static_cast<ColourClass>(c))] = a;
    }
    const double ball_err = eval::median_of(r.ball_rel_errors), beacon_err = eval::median_of(r.beacon_rel_errors),
                 goal_err = eval::median_of(r.goal_rel_errors);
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
    const double robot_err = eval::median_of(r.robot_rel_errors);
    if (!r.beacon_signed_rel_errors.empty()) {
      std::printf("  beacon distance bias (median signed error, + = long): %+.2f%%\n",
                  100 * eval::median_of(r.beacon_signed_rel_errors));
    }
    std::printf("  robots: recall %s of %d team views within %.1f m, precision %s of %d reports, median relative "
                "distance error %s (n=%zu)\n",
                pct(r.robot_recall()).c_str(), r.robot_positive, eval::kRobotRangeM, pct(r.robot_precision()).c_str(),
                r.robot_reports, pct(robot_err).c_str(), r.robot_rel_errors.size());
    levels.push_back({{"lighting", r.lighting},
                      {"frames", r.frames},
                      {"pixel_accuracy", r.pixel_accuracy()},
                      {"class_accuracy", classes},
                      {"ball_recall", r.ball_recall()},
                      {"ball_positive_frames", r.ball_positive_frames},
                      {"ball_precision", r.ball_precision()},
                      {"ball_detections", r.ball_detections},
                      {"false_balls_per_frame", r.false_balls_per_frame()},
                      {"no_ball_frames", r.no_ball_frames},
                      {"median_rel_error",
                       {{"ball", ball_err}, {"beacon", beacon_err}, {"goal", goal_err}, {"robot", robot_err}}},
                      {"beacon_median_signed_rel_error",
                       r.beacon_signed_rel_errors.empty() ? nlohmann::json() : nlohmann::json(eval::median_of(r.beacon_signed_rel_errors))},
                      {"robot_recall", r.robot_recall()},
                      {"robot_positive", r.robot_positive},
                      {"robot_precision", r.robot_precision()},
                      {"robot_reports", r.robot_reports},
                      {"beacons_misidentified", r.beacons_misidentified},
                      {"goals_wrong_colour", r.goals_wrong_colour}});
  }

  std::vector<Target> targets;
  if (const auto* full = level_at(results, 1.0)) {
    targets.push_back({"pixel_accuracy_full_light", full->pixel_accuracy(), 0.97, true});
    targets.push_back({"ball_recall_full_light", full->ball_recall(), 0.95, true});
    targets.push_back({"false_balls_per_frame_full_light", full->false_balls_per_frame(), 0.01, false});
    targets.push_back({"beacon_distance_error_full_light", eval::median_of(full->beacon_rel_errors), 0.10, false});
  }
  if (const auto* dim = level_at(results, 0.7)) {
    targets.push_back({"pixel_accuracy_70pct_light", dim->pixel_accuracy(), 0.90, true});
  }
  std::printf("\ntargets:\n");
  nlohmann::json tj = nlohmann::json::object();
  for (const Target& t : targets) {
    const bool met = t.value >= 0 && (t.at_least ? t.value >= t.limit : t.value <= t.limit);
    std::printf("  %-36s %s %s %s  %s\n", t.name, pct(t.value).c_str(), t.at_least ? ">=" : "<=", pct(t.limit).c_str(),
                met ? "met" : "NOT MET");
    tj[t.name] = {{"value", t.value}, {"limit", t.limit}, {"met", met}};
  }
  if (targets.empty()) std::printf("  (need lighting levels 1.0 and 0.7 to judge them)\n");
  if (o.json) {
    nlohmann::json j{{"seed", o.seed},           {"frames_per_level", o.frames}, {"colour_table", table_path},
                     {"held_out", held_out},     {"noise_sigma", o.noise},       {"levels", levels},
                     {"targets", tj}};
    std::printf("%s\n", j.dump().c_str());
  }
  return cli::kExitOk;
}

}  // namespace legged::launch
