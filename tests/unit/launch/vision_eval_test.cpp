// The vision-eval harness (launch/eval/vision_eval.h): the median helper,
// determinism, and that its scores respond to the colour table: the default
// table classifies held-out frames well, an empty table classifies nothing
// but the unclassified background and finds no ball.
#include <gtest/gtest.h>

#include "common/config/config_paths.h"
#include "launch/eval/vision_eval.h"
#include "robot/vision/default_colour_table.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::eval {
namespace {

struct Models {
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
  RobotModel robot = *RobotModel::load(config_dir() + "/robot.yaml");
};

TEST(VisionEval, DefaultTableScoresWellAndDeterministically) {
  const Models m;
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  ASSERT_TRUE(table.ok()) << table.status().message();
  VisionEvalParams p;
  p.frames_per_level = 30;
  p.lighting = {1.0};
  const auto a = run_vision_eval(m.field, m.robot, *table, robot::testing::committed_robot_distance(), p);
  const auto b = run_vision_eval(m.field, m.robot, *table, robot::testing::committed_robot_distance(), p);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].frames, 30);
  EXPECT_EQ(a[0].pixels, 30 * m.robot.camera.width_px * m.robot.camera.height_px);
  EXPECT_EQ(a[0].pixels_correct, b[0].pixels_correct);
  EXPECT_EQ(a[0].ball_detections, b[0].ball_detections);
  EXPECT_GT(a[0].pixel_accuracy(), 0.95);
  EXPECT_GT(a[0].ball_positive_frames, 0);
  EXPECT_GT(a[0].ball_recall(), 0.5);
  EXPECT_GT(a[0].beacon_frames, 0);
  EXPECT_EQ(a[0].beacon_frames_identified, b[0].beacon_frames_identified);
  EXPECT_GT(a[0].beacon_frame_recall(), 0.8);
}

// The hall and the light's colour reach the rendered frames: another hall
// moves the background's pixels, not the field's; a warmer light than the
// training light's moves the colours off the table's regions.
TEST(VisionEval, TheHallAndTheLightsColourChangeTheFrames) {
  const Models m;
  auto table = robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  ASSERT_TRUE(table.ok()) << table.status().message();
  VisionEvalParams p;
  p.frames_per_level = 30;
  p.lighting = {1.0};
  const auto base = run_vision_eval(m.field, m.robot, *table, robot::testing::committed_robot_distance(), p);
  p.hall_seed = 7;
  const auto hall = run_vision_eval(m.field, m.robot, *table, robot::testing::committed_robot_distance(), p);
  p.hall_seed = 2000;
  p.light_warmth = 0.2;
  const auto warm = run_vision_eval(m.field, m.robot, *table, robot::testing::committed_robot_distance(), p);
  const auto uncl = static_cast<size_t>(ColourClass::kUnclassified), green = static_cast<size_t>(ColourClass::kFieldGreen);
  EXPECT_NE(hall[0].confusion[uncl], base[0].confusion[uncl]);
  EXPECT_EQ(hall[0].confusion[green], base[0].confusion[green]);
  EXPECT_LT(warm[0].pixel_accuracy(), base[0].pixel_accuracy() - 0.1);
}

TEST(VisionEval, EmptyTableFindsNothing) {
  const Models m;
  VisionEvalParams p;
  p.frames_per_level = 10;
  p.lighting = {1.0};
  const auto r = run_vision_eval(m.field, m.robot, std::make_shared<robot::vision::ColourTable>(), robot::testing::committed_robot_distance(), p);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].ball_detections, 0);
  EXPECT_EQ(r[0].class_accuracy(ColourClass::kFieldGreen), 0.0);
  EXPECT_LT(r[0].pixel_accuracy(), 0.5);
  EXPECT_TRUE(r[0].beacon_rel_errors.empty());
}

}  // namespace
}  // namespace legged::eval
