// The robot distance curve fit (tools/robot_distance_fit/curve_fit.h):
// it recovers a known curve from exact samples, fits noisy ones with a
// small error, and refuses degenerate input. And the committed curve
// (configs/vision/robot_distance.yaml) is, to the byte, the file the fit
// makes today from the build's default colour table (curve_file.h).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/config/config_paths.h"
#include "common/core/rng.h"
#include "robot/perception/robots/robot_distance_file.h"
#include "robot/vision/default_colour_table.h"
#include "tools/robot_distance_fit/curve_file.h"
#include "tools/robot_distance_fit/curve_fit.h"

namespace legged::tools {
namespace {

std::vector<DistanceSample> samples_of(const robot::RobotDistanceFit& truth, double noise, uint64_t seed) {
  std::vector<DistanceSample> out;
  RngStream rng(seed, 1);
  for (int i = 0; i < 200; ++i) {
    const double avg = std::exp(rng.uniform(std::log(20.0), std::log(900.0)));
    const double d = robot::visual_distance_m(truth, avg) * (1.0 + noise * rng.normal());
    out.push_back({avg, d});
  }
  return out;
}

TEST(RobotDistanceFit, RecoversTheCurveFromExactSamples) {
  const robot::RobotDistanceFit truth{0.03, 9000.0, 1.8};
  const auto fit = fit_distance_curve(samples_of(truth, 0.0, 3));
  ASSERT_TRUE(fit.ok()) << fit.status().message();
  EXPECT_LT(fit->rms_relative_error, 0.01);
  // The curve, not necessarily each constant (A, B, C trade off), matches.
  for (double avg : {25.0, 100.0, 400.0, 850.0}) {
    const double want = robot::visual_distance_m(truth, avg);
    EXPECT_NEAR(robot::visual_distance_m(fit->fit, avg), want, 0.01 * want) << avg;
  }
}

TEST(RobotDistanceFit, NoisySamplesFitToTheNoiseLevel) {
  const robot::RobotDistanceFit truth{0.05, 3000.0, 1.2};
  const auto fit = fit_distance_curve(samples_of(truth, 0.10, 5));
  ASSERT_TRUE(fit.ok());
  EXPECT_EQ(fit->samples, 200);
  EXPECT_LT(fit->rms_relative_error, 0.12);
  EXPECT_GT(fit->rms_relative_error, 0.07);
  EXPECT_NEAR(robot::visual_distance_m(fit->fit, 150.0), robot::visual_distance_m(truth, 150.0),
              0.05 * robot::visual_distance_m(truth, 150.0));
}

TEST(RobotDistanceFit, RefusesTooFewOrNonPositiveSamples) {
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, 0.4}}).ok());
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, 0.4}, {0.0, 0.3}}).ok());
  EXPECT_FALSE(fit_distance_curve({{10.0, 0.5}, {20.0, -0.4}, {30.0, 0.3}}).ok());
}

TEST(RobotDistanceFit, TheCommittedCurveIsWhatTheFitMakesToday) {
  const std::string cfg = config_dir();
  auto field = FieldModel::load(cfg + "/field.yaml");
  ASSERT_TRUE(field.ok()) << field.status().message();
  auto model = RobotModel::load(cfg + "/robot.yaml");
  ASSERT_TRUE(model.ok()) << model.status().message();
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  ASSERT_TRUE(table.ok()) << table.status().message();
  FitCommand command;  // the defaults: what the committed file's header says was run
  command.out = "configs/vision/robot_distance.yaml";
  auto fit = fit_robot_distance(*field, *model, *table, command.params);
  ASSERT_TRUE(fit.ok()) << fit.status().message();

  const std::string path = robot::robot_distance_path(cfg);
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::ostringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), curve_file_text(*fit, command))
      << path << " is not what the fit makes today: remake it (cmake --build build --target robot_distance_curve) "
      << "and say in the commit whether matches changed";
}

TEST(RobotDistanceFit, TheFileSaysTheCommandThatMadeIt) {
  FitCommand c;
  c.out = "configs/vision/robot_distance.yaml";
  EXPECT_EQ(fit_command_line(c), "build/bin/robot_distance_fit --out configs/vision/robot_distance.yaml");
  c.params.count = 2000;
  c.params.noise_sigma = 3.5;
  c.colour_table = "my.lct";
  c.out = "/tmp/curve.yaml";
  EXPECT_EQ(fit_command_line(c),
            "build/bin/robot_distance_fit --colour-table my.lct --samples 2000 --noise 3.5 --out /tmp/curve.yaml");
  FittedCurve f;
  f.result.fit = {0.02, 20000.0, 2.0};
  f.result.samples = 10;
  f.rendered = 20;
  const std::string text = curve_file_text(f, c);
  EXPECT_NE(text.find("\n#   " + fit_command_line(c) + "\n"), std::string::npos) << text;
  auto back = robot::parse_robot_distance(text, "curve.yaml");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->a_m, 0.02);
  EXPECT_EQ(back->b_px, 20000.0);
  EXPECT_EQ(back->c, 2.0);
}

}  // namespace
}  // namespace legged::tools
