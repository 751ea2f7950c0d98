// Behaviour of the image camera: base colours where the labels say, the
// lighting level, seeded noise, motion blur mixing red and yellow into
// orange, ball shading, truth and resolutions.
#include "worldsim/camera/image_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace legged::worldsim {
namespace {

class ImageCameraTest : public ::testing::Test {
 protected:
  ImageCameraTest() {
    for (int i = 0; i < kMaxRobots; ++i) {
      scene_.robots[i].id = *RobotId::from_wire(static_cast<uint32_t>(i));
      scene_.robots[i].on_field = false;
    }
    // Viewer near the centre looking at the yellow goal end: carpet, walls,
    // beacons, a goal, the ball and a red robot in view.
    scene_.robots[3].on_field = true;
    scene_.robots[3].pose = {0.2, 0.0, 0.0};
    scene_.robots[3].head_tilt_rad = -0.15;
    scene_.robots[0].on_field = true;
    scene_.robots[0].pose = {0.8, 0.25, kPi / 2};
    scene_.ball_m = {0.8, -0.15};
  }

  static ImageCameraDef def_with(double lighting, double noise) {
    ImageCameraDef d;
    d.lighting = lighting;
    d.noise_sigma = noise;
    return d;
  }

  FieldModel field_;
  RobotModel model_;
  Scene scene_;
  static constexpr int kViewer = 3;
};

TEST_F(ImageCameraTest, PixelsHaveTheirClassBaseColourWithinNoise) {
  const ImageCamera cam(field_, model_, def_with(1.0, 2.0));
  LabelImage truth;
  const YuvFrame f = cam.render(scene_, kViewer, 11, 5, 0.0, &truth);
  ASSERT_EQ(f.width, 88);
  ASSERT_EQ(f.height, 60);
  ASSERT_EQ(f.yuv.size(), 88u * 60u * 3u);
  struct Sum {
    double y = 0, u = 0, v = 0;
    int n = 0;
    double worst = 0;
  };
  std::map<ColourClass, Sum> sums;
  for (size_t k = 0; k < truth.labels.size(); ++k) {
    const ColourClass c = truth.labels[k];
    if (c == ColourClass::kUnclassified || c == ColourClass::kOrange) continue;  // orange is shaded
    const Yuv b = base_yuv(c);
    Sum& s = sums[c];
    const double dy = f.yuv[3 * k] - b.y, du = f.yuv[3 * k + 1] - b.u, dv = f.yuv[3 * k + 2] - b.v;
    s.y += dy;
    s.u += du;
    s.v += dv;
    ++s.n;
    s.worst = std::max({s.worst, std::fabs(dy), std::fabs(du), std::fabs(dv)});
  }
  for (ColourClass c : {ColourClass::kFieldGreen, ColourClass::kWhite, ColourClass::kYellow, ColourClass::kRobotRed}) {
    ASSERT_GT(sums[c].n, 20) << colour_class_name(c) << " should be in view";
  }
  for (const auto& [c, s] : sums) {
    EXPECT_NEAR(s.y / s.n, 0.0, 1.0) << colour_class_name(c);
    EXPECT_NEAR(s.u / s.n, 0.0, 1.0) << colour_class_name(c);
    EXPECT_NEAR(s.v / s.n, 0.0, 1.0) << colour_class_name(c);
    EXPECT_LE(s.worst, 12.5) << colour_class_name(c) << ": more than 6 sigma off";
  }
}

TEST_F(ImageCameraTest, BallIsOrangeAndDarkerTowardItsBottomRim) {
  const ImageCamera cam(field_, model_, def_with(1.0, 0.0));
  LabelImage truth;
  std::vector<VisibleObject> objects;
  const YuvFrame f = cam.render(scene_, kViewer, 1, 0, 0.0, &truth, &objects);
  const VisibleObject* ball = nullptr;
  for (const VisibleObject& o : objects) {
    if (o.object == object_id::kBall) ball = &o;
  }
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(object_name(ball->object), "ball");
  ASSERT_GE(ball->y_max_px - ball->y_min_px, 4);
  const int cx = (ball->x_min_px + ball->x_max_px) / 2, cy = (ball->y_min_px + ball->y_max_px) / 2;
  auto y_at = [&](int x, int y) { return f.yuv[3 * (static_cast<size_t>(y) * f.width + x)]; };
  ASSERT_EQ(truth.at(cx, cy), ColourClass::kOrange);
  ASSERT_EQ(truth.at(cx, ball->y_max_px), ColourClass::kOrange);
  EXPECT_GT(y_at(cx, cy), y_at(cx, ball->y_max_px) + 15);
  EXPECT_GT(y_at(cx, ball->y_min_px), y_at(cx, ball->y_max_px));
  const size_t k = 3 * (static_cast<size_t>(cy) * f.width + cx);
  EXPECT_LT(f.yuv[k + 1], 100);  // U low, V high: orange
  EXPECT_GT(f.yuv[k + 2], 170);
}

TEST_F(ImageCameraTest, HalfLightHalvesYAndCompressesChroma) {
  const ImageCamera full(field_, model_, def_with(1.0, 0.0));
  const ImageCamera half(field_, model_, def_with(0.5, 0.0));
  const YuvFrame a = full.render(scene_, kViewer, 1, 0, 0.0);
  const YuvFrame b = half.render(scene_, kViewer, 1, 0, 0.0);
  double ya = 0, yb = 0, ca = 0, cb = 0;
  for (size_t k = 0; k < a.yuv.size(); k += 3) {
    ya += a.yuv[k];
    yb += b.yuv[k];
    ca += std::fabs(a.yuv[k + 1] - 128.0) + std::fabs(a.yuv[k + 2] - 128.0);
    cb += std::fabs(b.yuv[k + 1] - 128.0) + std::fabs(b.yuv[k + 2] - 128.0);
  }
  EXPECT_NEAR(yb / ya, 0.5, 0.02);
  EXPECT_NEAR(cb / ca, 0.75, 0.02);  // 1 - 0.5 * (1 - 0.5)
}

// A warmer light scales red up and blue down: a white surface gains V
// (Cr) and loses U (Cb); a whiter (bluer) light does the opposite.
// White (229, 126, 128), RGB (230, 230, 225), under warmth 0.2 is RGB
// (275, 230, 180): U 95.7, V 154.6.
TEST_F(ImageCameraTest, TheLightsWarmthTintsWhite) {
  auto mean_white_uv = [&](double warmth) {
    ImageCameraDef d = def_with(1.0, 0.0);
    d.light_warmth = warmth;
    LabelImage truth;
    const YuvFrame f = ImageCamera(field_, model_, d).render(scene_, kViewer, 1, 0, 0.0, &truth);
    double u = 0, v = 0;
    int n = 0;
    for (size_t k = 0; k < truth.labels.size(); ++k) {
      if (truth.labels[k] != ColourClass::kWhite) continue;
      u += f.yuv[3 * k + 1];
      v += f.yuv[3 * k + 2];
      ++n;
    }
    EXPECT_GT(n, 50);
    return std::pair{u / n, v / n};
  };
  const auto [u0, v0] = mean_white_uv(0.0);
  const auto [uw, vw] = mean_white_uv(0.2);
  const auto [uc, vc] = mean_white_uv(-0.2);
  EXPECT_NEAR(u0, 126.0, 1.0);
  EXPECT_NEAR(v0, 128.0, 1.0);
  EXPECT_NEAR(uw, 95.7, 1.0);
  EXPECT_NEAR(vw, 154.6, 1.0);
  EXPECT_LT(uw, u0 - 20);
  EXPECT_GT(uc, u0 + 20);
  EXPECT_LT(vc, v0 - 20);
}

TEST_F(ImageCameraTest, NoiseIsSeededPerRobotAndTick) {
  const ImageCamera cam(field_, model_, def_with(1.0, 2.0));
  const ImageCamera clean(field_, model_, def_with(1.0, 0.0));
  const YuvFrame a = cam.render(scene_, kViewer, 42, 7, 0.0);
  EXPECT_EQ(a.yuv, cam.render(scene_, kViewer, 42, 7, 0.0).yuv);
  EXPECT_NE(a.yuv, cam.render(scene_, kViewer, 42, 8, 0.0).yuv);
  EXPECT_NE(a.yuv, cam.render(scene_, kViewer, 43, 7, 0.0).yuv);
  Scene other = scene_;
  std::swap(other.robots[kViewer].pose, other.robots[4].pose);
  other.robots[4].on_field = true;
  other.robots[4].head_tilt_rad = scene_.robots[kViewer].head_tilt_rad;
  other.robots[kViewer].on_field = false;
  const YuvFrame as_other = cam.render(other, 4, 42, 7, 0.0);
  EXPECT_NE(a.yuv, as_other.yuv);  // same view, another robot's noise
  EXPECT_EQ(clean.render(other, 4, 42, 7, 0.0).yuv, clean.render(scene_, kViewer, 42, 7, 0.0).yuv);
  // Its spread is the configured sigma.
  const YuvFrame c = clean.render(scene_, kViewer, 42, 7, 0.0);
  double s2 = 0;
  int n = 0;
  for (size_t k = 0; k < a.yuv.size(); ++k) {
    if (c.yuv[k] < 10 || c.yuv[k] > 245) continue;  // clamping would shrink the spread
    const double d = static_cast<double>(a.yuv[k]) - c.yuv[k];
    s2 += d * d;
    ++n;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), std::sqrt(2.0 * 2.0 + 1.0 / 12.0), 0.15);
}

TEST_F(ImageCameraTest, MotionBlurMixesRedBesideYellowIntoOrange) {
  // A red robot side-on right in front of the yellow goal.
  scene_.robots[kViewer].pose = {0.6, 0.0, 0.0};
  scene_.robots[kViewer].head_tilt_rad = -0.05;
  scene_.robots[0].pose = {1.05, 0.2, kPi / 2};
  scene_.ball_m = {-1.0, 0.5};
  const ImageCamera still(field_, model_, def_with(1.0, 0.0));
  const ImageCamera moving(field_, model_, def_with(1.0, 0.0));
  LabelImage truth;
  const YuvFrame sharp = still.render(scene_, kViewer, 1, 0, 0.0, &truth);
  const double speed = 3.0;  // rad/s: about 8 px of blur at 88x60
  ASSERT_GT(moving.blur_px_per_radps() * speed, 4.0);
  const YuvFrame blurred = moving.render(scene_, kViewer, 1, 0, speed);
  const Yuv red = base_yuv(ColourClass::kRobotRed), yellow = base_yuv(ColourClass::kYellow),
            orange = base_yuv(ColourClass::kOrange);
  auto dist = [](double y, double u, double v, const Yuv& c) {
    return std::sqrt((y - c.y) * (y - c.y) + (u - c.u) * (u - c.u) + (v - c.v) * (v - c.v));
  };
  // Nearest point of the shaded ball's colours (shade 0.5..1).
  auto dist_orange = [&](double y, double u, double v) {
    double best = 1e9;
    for (double s = 0.5; s <= 1.0001; s += 0.01) {
      best = std::min(best, dist(y, u, v, {static_cast<float>(orange.y * s), static_cast<float>(128 + (orange.u - 128) * s),
                                           static_cast<float>(128 + (orange.v - 128) * s)}));
    }
    return best;
  };
  int boundaries = 0, orange_like = 0;
  for (int y = 0; y < truth.height; ++y) {
    for (int x = 1; x < truth.width; ++x) {
      const ColourClass l = truth.at(x - 1, y), r = truth.at(x, y);
      const bool ry = l == ColourClass::kRobotRed && r == ColourClass::kYellow;
      const bool yr = l == ColourClass::kYellow && r == ColourClass::kRobotRed;
      if (!ry && !yr) continue;
      ++boundaries;
      const int xm = ry ? x - 1 : x;  // the red pixel at the boundary
      const size_t k = 3 * (static_cast<size_t>(y) * truth.width + xm);
      const double py = blurred.yuv[k], pu = blurred.yuv[k + 1], pv = blurred.yuv[k + 2];
      // Sharp: the pixel is plainly red.
      EXPECT_LT(dist(sharp.yuv[k], sharp.yuv[k + 1], sharp.yuv[k + 2], red), 2.0);
      const double d_orange = dist_orange(py, pu, pv);
      if (d_orange < dist(py, pu, pv, red) && d_orange < dist(py, pu, pv, yellow) && pu < 100 && pv > 150) {
        ++orange_like;
      }
    }
  }
  ASSERT_GE(boundaries, 4) << "the scene should show red beside yellow";
  EXPECT_EQ(orange_like, boundaries);
}

TEST_F(ImageCameraTest, TruthIsTheBlobCameraLabelBuffer) {
  const ImageCamera cam(field_, model_, def_with(0.85, 2.0));
  LabelImage truth;
  cam.render(scene_, kViewer, 3, 4, 2.0, &truth);
  const BlobCamera blobs(field_, model_);
  const LabelImage expected = blobs.render_labels(scene_, kViewer);
  EXPECT_EQ(truth.labels, expected.labels);
}

TEST_F(ImageCameraTest, OtherResolutionsAndBackgroundAboveTheWalls) {
  for (auto [w, h] : {std::pair{176, 120}, std::pair{44, 30}}) {
    ImageCameraDef d;
    d.width_px = w;
    d.height_px = h;
    const ImageCamera cam(field_, model_, d);
    LabelImage truth;
    const YuvFrame f = cam.render(scene_, kViewer, 1, 0, 0.0, &truth);
    EXPECT_EQ(f.width, w);
    EXPECT_EQ(f.height, h);
    EXPECT_EQ(f.yuv.size(), static_cast<size_t>(w) * h * 3);
    EXPECT_EQ(truth.labels.size(), static_cast<size_t>(w) * h);
  }
  // Looking up over the wall: the top rows are hall, labelled unclassified,
  // and not all one colour.
  scene_.robots[kViewer].head_tilt_rad = 0.05;
  scene_.robots[kViewer].pose = {1.0, 0.0, kPi / 2};
  const ImageCamera cam(field_, model_, def_with(1.0, 0.0));
  LabelImage truth;
  const YuvFrame f = cam.render(scene_, kViewer, 1, 0, 0.0, &truth);
  int hall = 0;
  std::map<int, int> colours;
  for (int x = 0; x < f.width; ++x) {
    if (truth.at(x, 0) != ColourClass::kUnclassified) continue;
    ++hall;
    const size_t k = 3 * static_cast<size_t>(x);
    ++colours[f.yuv[k] * 65536 + f.yuv[k + 1] * 256 + f.yuv[k + 2]];
  }
  EXPECT_GT(hall, 40);
  EXPECT_GE(colours.size(), 3u);
}

}  // namespace
}  // namespace legged::worldsim
