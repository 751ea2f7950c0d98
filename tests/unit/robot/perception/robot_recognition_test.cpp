// The seed's Robot Recognition Algorithm pieces (seed 4.3.2), pinned on
// hand-made blobs: the patch feature with its noise floor and large-patch
// rule, the distance curve, the IR rules and the sanity checks.
#include <gtest/gtest.h>

#include <cmath>

#include "common/config/config_paths.h"
#include "robot/perception/camera_view.h"
#include "robot/perception/perceive.h"
#include "robot/perception/robots/recognise_robots.h"
#include "robot/perception/robots/robot_distance.h"
#include "robot/perception/robots/robot_sanity_checks.h"
#include "robot/perception/robots/uniform_patches.h"
#include "tests/unit/robot/box_blob.h"
#include "tests/unit/robot/committed_robot_distance.h"

namespace legged::robot {
namespace {

constexpr auto blob = testing::box_blob;

TEST(UniformPatches, NoiseFloorIsLargestPatchOverN) {
  UniformPatchParams p;
  p.noise_floor_divisor = 8.0;
  p.min_patch_pixels = 1;
  p.large_patch_ratio = 100.0;  // no multiple counting here
  const BlobList blobs = {blob(ColourClass::kRobotRed, 10, 10, 29, 19, 160),
                          blob(ColourClass::kRobotRed, 40, 10, 44, 14, 20),  // = 160/8: kept
                          blob(ColourClass::kRobotRed, 50, 10, 52, 14, 19),  // below: noise
                          blob(ColourClass::kRobotBlue, 0, 0, 30, 30, 500)};
  const UniformPatches g = group_uniform_patches(blobs, ColourClass::kRobotRed, p);
  ASSERT_EQ(g.blob_indices.size(), 2u);
  EXPECT_EQ(g.blob_indices[0], 0);
  EXPECT_EQ(g.blob_indices[1], 1);
  EXPECT_EQ(g.total_pixels, 180u);
  EXPECT_DOUBLE_EQ(g.counted_patches, 2.0);
  EXPECT_DOUBLE_EQ(g.avg_pixels, 90.0);
  EXPECT_EQ(g.x_min_px, 10);
  EXPECT_EQ(g.x_max_px, 44);
}

TEST(UniformPatches, LargePatchCountsAsSeveral) {
  UniformPatchParams p;
  p.noise_floor_divisor = 10.0;
  p.min_patch_pixels = 1;
  p.large_patch_ratio = 3.0;
  const BlobList blobs = {blob(ColourClass::kRobotBlue, 0, 0, 9, 9, 100),
                          blob(ColourClass::kRobotBlue, 20, 0, 24, 4, 25)};
  const UniformPatches g = group_uniform_patches(blobs, ColourClass::kRobotBlue, p);
  // 100 px is 4 times the smallest patch: counted as 4, plus the small one.
  EXPECT_DOUBLE_EQ(g.counted_patches, 5.0);
  EXPECT_DOUBLE_EQ(g.avg_pixels, 25.0);
}

TEST(UniformPatches, NoBlobOfTheColourIsEmpty) {
  const BlobList blobs = {blob(ColourClass::kOrange, 0, 0, 5, 5, 30)};
  EXPECT_TRUE(group_uniform_patches(blobs, ColourClass::kRobotRed).empty());
}

TEST(RobotDistance, CurveIsTheSeedsFormula) {
  const RobotDistanceFit fit{0.05, 2000.0, 1.5};
  EXPECT_NEAR(visual_distance_m(fit, 100.0), 0.05 * std::pow(std::log(20.0), 1.5), 1e-12);
  // Fewer pixels: farther.
  EXPECT_GT(visual_distance_m(fit, 50.0), visual_distance_m(fit, 100.0));
  // Beyond B the log is floored: small, positive, finite.
  const double close = visual_distance_m(fit, 5000.0);
  EXPECT_GT(close, 0.0);
  EXPECT_LT(close, 0.01);
}

TEST(RobotDistance, IrReplacesVisualByTheSeedsRules) {
  const IrDef ir;  // readings in [0.10, 0.80], 1.501 = no target
  const double ahead = 0.0, aside = 30.0 * kPi / 180.0;
  // 1. shorter than visual but by no more than 15 cm, any heading.
  EXPECT_TRUE(fuse_ir(0.50, 0.40, aside, ir).from_ir);
  EXPECT_DOUBLE_EQ(fuse_ir(0.50, 0.40, aside, ir).distance_m, 0.40);
  EXPECT_FALSE(fuse_ir(0.50, 0.30, aside, ir).from_ir);  // 20 cm shorter
  EXPECT_FALSE(fuse_ir(0.50, 0.55, ahead, ir).from_ir);  // longer
  // 2. under 25 cm and straight ahead (|heading| < 20 degrees).
  EXPECT_TRUE(fuse_ir(0.60, 0.20, ahead, ir).from_ir);
  EXPECT_TRUE(fuse_ir(0.60, 0.20, 19.0 * kPi / 180.0, ir).from_ir);
  EXPECT_FALSE(fuse_ir(0.60, 0.20, aside, ir).from_ir);
  // No reading (full range) or one outside the sensor's range: visual.
  EXPECT_FALSE(fuse_ir(0.50, ir.no_target_m, ahead, ir).from_ir);
  EXPECT_FALSE(fuse_ir(0.12, 0.05, ahead, ir).from_ir);
  EXPECT_DOUBLE_EQ(fuse_ir(0.50, ir.no_target_m, ahead, ir).distance_m, 0.50);
}

struct Fixture {
  RobotModel model = *RobotModel::load(config_dir() + "/robot.yaml");
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
};

// The uniform band of a robot standing `d` m ahead, seen with a level head:
// its vertical pixel span from the camera model, a box 12 cm wide.
Blob uniform_ahead(const Fixture& f, double d, ColourClass c, double fill = 1.0) {
  const CameraView view(f.model, 0.0, 0.0);
  const PinholeModel pin(f.model.camera);
  const double eye = view.position_m().z;
  const double z0 = f.model.body.uniform_height_m, z1 = z0 + f.model.body.uniform_size_m;
  const int top = static_cast<int>(std::round(pin.height_px / 2.0 + pin.fy * (eye - z1) / d));
  const int bottom = static_cast<int>(std::round(pin.height_px / 2.0 + pin.fy * (eye - z0) / d)) - 1;
  const int half_w = static_cast<int>(std::round(pin.fx * 0.06 / d));
  const int x0 = pin.width_px / 2 - half_w, x1 = pin.width_px / 2 + half_w - 1;
  const auto pixels = static_cast<uint32_t>(fill * (x1 - x0 + 1) * (bottom - top + 1));
  return blob(c, x0, top, x1, bottom, pixels);
}

TEST(RobotSanityChecks, HeightAgreesWithTheTrueDistanceOnly) {
  Fixture f;
  const CameraView view(f.model, 0.0, 0.0);
  const UniformPatches g =
      group_uniform_patches({uniform_ahead(f, 0.4, ColourClass::kRobotRed)}, ColourClass::kRobotRed);
  EXPECT_NEAR(uniform_height_ratio(g, 0.4, view, f.model.body), 1.0, 0.15);
  EXPECT_TRUE(uniform_height_consistent(g, 0.4, view, f.model.body, 2.0));
  // A distance far too long for the band's height: partly out of view.
  EXPECT_FALSE(uniform_height_consistent(g, 1.2, view, f.model.body, 2.0));
  // Far too short: too many pixels for the band.
  EXPECT_FALSE(uniform_height_consistent(g, 0.15, view, f.model.body, 2.0));
  EXPECT_TRUE(uniform_below_horizon(g, view));
  EXPECT_TRUE(within_robot_range(0.6, 0.6));
  EXPECT_FALSE(within_robot_range(0.61, 0.6));
}

TEST(RobotSanityChecks, UniformColourAboveTheHorizonIsNoRobot) {
  Fixture f;
  const CameraView view(f.model, 0.0, 0.0);
  const UniformPatches g = group_uniform_patches({blob(ColourClass::kRobotBlue, 40, 5, 50, 12, 88)},
                                                 ColourClass::kRobotBlue);
  EXPECT_FALSE(uniform_below_horizon(g, view));
}

TEST(RecogniseRobot, IrCloseAheadGivesTheDistanceAndFullConfidence) {
  Fixture f;
  const CameraView view(f.model, 0.0, 0.0);
  RobotRecognitionParams p;
  p.fit = {0.05, 5000.0, 1.0};  // any curve: the IR decides here
  const BlobList blobs = {uniform_ahead(f, 0.2, ColourClass::kRobotBlue)};
  const auto r = recognise_robot(blobs, TeamColour::kBlue, 0.2, view, f.model, p);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->from_ir);
  EXPECT_EQ(r->team, TeamColour::kBlue);
  EXPECT_DOUBLE_EQ(r->camera_distance_m, 0.2);
  EXPECT_DOUBLE_EQ(r->object.confidence, 1000.0);
  EXPECT_NEAR(r->object.bearing_rad, 0.0, 0.02);
  // Measured from the neck: the camera is snout_length_m ahead of it.
  EXPECT_NEAR(r->object.distance_m, 0.2 + f.model.head.snout_length_m, 0.01);
  // The other team's colour is not there.
  EXPECT_FALSE(recognise_robot(blobs, TeamColour::kRed, 0.2, view, f.model, p).has_value());
}

TEST(RecogniseRobot, BeyondTheSeedsRangeIsDropped) {
  Fixture f;
  const CameraView view(f.model, 0.0, 0.0);
  RobotRecognitionParams p;
  const Blob far = uniform_ahead(f, 0.9, ColourClass::kRobotRed);
  // A curve that reads this blob's size as 0.9 m.
  p.fit = {0.9, std::exp(1.0) * far.pixel_count, 1.0};
  EXPECT_FALSE(recognise_robot({far}, TeamColour::kRed, f.model.ir.no_target_m, view, f.model, p).has_value());
  p.max_range_m = 1.0;
  const auto r = recognise_robot({far}, TeamColour::kRed, f.model.ir.no_target_m, view, f.model, p);
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->from_ir);
  EXPECT_NEAR(r->camera_distance_m, 0.9, 1e-9);
  EXPECT_GT(r->object.confidence, 500.0);
}

TEST(Perceive, ReportsRobotsOfBothTeamsWithTheIr) {
  Fixture f;
  JointAngles head;
  const Blob red = uniform_ahead(f, 0.16, ColourClass::kRobotRed);
  // A blue robot front-on 0.40 m away, 30 px right (20.5 degrees, just off
  // "straight ahead"): the build's fitted curve measures it; the IR (0.16
  // m, on the red one) is more than 15 cm short of it.
  Blob blue = uniform_ahead(f, 0.40, ColourClass::kRobotBlue);
  blue.x_min_px += 30;
  blue.x_max_px += 30;
  blue.centroid_x_px += 30;
  const Percepts p = perceive({red, blue}, head, 0.16, f.model, f.field, testing::committed_robot_distance());
  ASSERT_EQ(p.robots.size(), 2u);
  EXPECT_EQ(p.robots[0].team, TeamColour::kRed);
  EXPECT_TRUE(p.robots[0].from_ir);  // straight ahead and close
  EXPECT_EQ(p.robots[1].team, TeamColour::kBlue);
  EXPECT_FALSE(p.robots[1].from_ir);
  EXPECT_NEAR(p.robots[1].camera_distance_m, 0.40, 0.40 * 0.4);
  EXPECT_LT(p.robots[1].object.bearing_rad, -0.2);  // to the right
}

}  // namespace
}  // namespace legged::robot
