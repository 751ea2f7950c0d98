// Golden images of the image camera: a fixed, seeded set of scenes (random
// poses across the field and hand-placed ones at the walls, corners, goals,
// beacons, with near-plane clipping, occlusion and views over the walls),
// rendered at four resolutions and five camera settings (noise, lighting,
// blur from none to the clamp). Each case's 64-bit FNV-1a hashes of the YUV
// bytes and of the truth (labels, visible objects, the blob camera's blobs)
// must stay exactly as recorded: the render may be made faster, never
// different, so that matches do not change.
//
// To print the table after a deliberate change of the images:
//   LEGGED_GOLDEN_PRINT=1 build/bin/worldsim_image_camera_golden_test
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "common/core/hash.h"
#include "common/core/rng.h"
#include "worldsim/camera/image_camera.h"
#include "image_camera_golden_table.h"

namespace legged::worldsim {
namespace {

constexpr double kPiD = 3.14159265358979323846;

SceneRobot robot_at(int wire, double x, double y, double heading, double tilt = -0.3, double pan = 0.0) {
  SceneRobot r;
  r.id = *RobotId::from_wire(static_cast<uint32_t>(wire));
  r.pose = {x, y, heading};
  r.head_tilt_rad = tilt;
  r.head_pan_rad = pan;
  r.on_field = true;
  return r;
}

// Robots anywhere in and just beyond the field (some off it), the ball
// anywhere including inside the goals, heads over their whole range (most
// looking far enough up to see more than carpet).
Scene random_scene(uint64_t seed) {
  RngStream rng(seed, 0x601D);
  Scene s;
  s.ball_m = {rng.uniform(-1.75, 1.75), rng.uniform(-1.05, 1.05)};
  for (int id = 0; id < kMaxRobots; ++id) {
    const double x = rng.uniform(-1.55, 1.55), y = rng.uniform(-1.02, 1.02);
    const double heading = rng.uniform(-kPiD, kPiD);
    const double tilt = rng.bernoulli(0.2) ? rng.uniform(-1.39, -0.6) : rng.uniform(-0.6, 0.05);
    s.robots[id] = robot_at(id, x, y, heading, tilt, rng.uniform(-1.6, 1.6));
    s.robots[id].on_field = rng.bernoulli(0.85);
    if (rng.bernoulli(0.15)) s.robots[id].head_roll_rad = rng.uniform(-0.4, 0.4);
  }
  return s;
}

// Hand-placed scenes; the viewer is robot 0 unless stated.
std::vector<Scene> special_scenes() {
  std::vector<Scene> out;
  auto base = [] {
    Scene s;
    for (int id = 0; id < kMaxRobots; ++id) {
      s.robots[id] = robot_at(id, -1.0 + 0.4 * id, -0.95, kPiD / 2);
      s.robots[id].on_field = false;
    }
    s.robots[0].on_field = true;
    s.ball_m = {0.0, 0.0};
    return s;
  };
  Scene s = base();
  s.robots[0] = robot_at(0, 1.42, 0.92, kPiD / 4, 0.0);  // into the corner bevel
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.0, -0.99, -kPiD / 2, 0.05);  // against the side wall, over it
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.3, 0.1, 0.7, -1.39);  // straight down at the ball
  s.ball_m = {0.45, 0.2};
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.0, 0.0, 0.0, -0.45);  // ball at the snout
  s.ball_m = {0.2, 0.0};
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.0, 0.0, 0.0, -0.2);  // a robot beside and behind the camera
  s.robots[1] = robot_at(1, 0.12, 0.09, 0.3);
  s.robots[2] = robot_at(2, 0.35, -0.05, 2.0);
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.9, 0.05, 0.0, -0.1);  // ball in the yellow goal
  s.ball_m = {1.6, 0.1};
  s.robots[3] = robot_at(3, 1.3, -0.2, kPiD);
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, -1.62, 0.0, 0.0, -0.2);  // viewer in the blue goal, ball there too
  s.ball_m = {-1.58, 0.2};
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 1.3, 0.85, 0.5, 0.05);  // close to a beacon
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, -0.5, 0.3, 1.0, 0.05, 1.62);  // full pan, head up, rolled
  s.robots[0].head_roll_rad = 0.3;
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, -1.2, 0.0, 0.0, -0.05);  // a queue of robots, each hiding the next
  for (int id = 1; id < kMaxRobots; ++id) s.robots[id] = robot_at(id, -1.0 + 0.3 * id, 0.04 * id, 0.4 * id);
  s.ball_m = {-0.1, 0.05};
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.2, 0.0, kPiD, 0.05);  // across the hall's +-pi seam
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 2.4, 0.3, kPiD - 0.1, -0.1);  // off the field, looking in
  s.robots[1] = robot_at(1, 1.2, 0.0, 0.0);
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, 0.5, 0.5, -2.0, -0.3);  // a robot standing on the viewer
  s.robots[4] = robot_at(4, 0.5, 0.5, 1.0);
  out.push_back(s);
  s = base();
  s.robots[0] = robot_at(0, -0.7, -0.6, 0.0, 0.05, -1.62);  // ball far outside the hall
  s.ball_m = {9.0, -7.0};
  out.push_back(s);
  return out;
}

struct Setting {
  ImageCameraDef def;
  double speed_radps;
};

std::vector<Setting> settings(int w, int h) {
  std::vector<Setting> out(5);
  for (Setting& s : out) {
    s.def.width_px = w;
    s.def.height_px = h;
  }
  out[0].speed_radps = 0.0;  // the match default
  out[1].speed_radps = 3.0;  // about 8 px of blur at 88x60
  out[2].def.lighting = 0.7;
  out[2].def.noise_sigma = 0.0;
  out[2].speed_radps = -0.7;
  out[3].def.noise_sigma = 3.5;
  out[3].def.ball_shading = false;
  out[3].def.lighting = 1.2;
  out[3].speed_radps = 25.0;  // clamped at max_blur_px
  out[4].def.hall_seed = 7;
  out[4].speed_radps = 0.02;  // just over the blur threshold
  return out;
}

struct Resolution {
  int w, h;
};
constexpr Resolution kResolutions[] = {{88, 60}, {44, 30}, {176, 120}, {61, 43}};

uint64_t truth_hash(const LabelImage& truth, const std::vector<VisibleObject>& objects, const BlobList& blobs) {
  Fnv1a64 h;
  for (ColourClass c : truth.labels) h.add(static_cast<uint64_t>(c));
  for (const VisibleObject& o : objects) {
    h.add(static_cast<uint64_t>(o.object));
    h.add(static_cast<uint64_t>(o.colour));
    for (int v : {o.pixel_count, o.x_min_px, o.y_min_px, o.x_max_px, o.y_max_px}) h.add(static_cast<int64_t>(v));
  }
  for (const Blob& b : blobs) {
    h.add(static_cast<uint64_t>(b.colour));
    for (int v : {b.x_min_px, b.y_min_px, b.x_max_px, b.y_max_px}) h.add(static_cast<int64_t>(v));
    h.add(static_cast<uint64_t>(b.pixel_count));
    h.add(b.centroid_x_px);
    h.add(b.centroid_y_px);
  }
  return h.value();
}

TEST(ImageCameraGolden, EveryCaseRendersTheRecordedBytes) {
  std::vector<Scene> scenes;
  std::vector<int> viewers;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    scenes.push_back(random_scene(seed));
    viewers.push_back(static_cast<int>(seed % kMaxRobots));
  }
  for (const Scene& s : special_scenes()) {
    scenes.push_back(s);
    viewers.push_back(0);
  }
  const bool print = std::getenv("LEGGED_GOLDEN_PRINT") != nullptr;
  const FieldModel field;
  const RobotModel model;
  size_t at = 0;
  int mismatches = 0;
  for (const Resolution& res : kResolutions) {
    const std::vector<Setting> ss = settings(res.w, res.h);
    std::vector<std::unique_ptr<ImageCamera>> owned;
    for (const Setting& s : ss) owned.push_back(std::make_unique<ImageCamera>(field, model, s.def));
    RobotModel blob_model = model;
    blob_model.camera.width_px = res.w;
    blob_model.camera.height_px = res.h;
    const BlobCamera blobs(field, blob_model);
    for (size_t k = 0; k < scenes.size(); ++k) {
      const size_t v = k % ss.size();
      LabelImage truth;
      std::vector<VisibleObject> objects;
      const YuvFrame f = owned[v]->render(scenes[k], viewers[k], 0xC0FFEE + k, static_cast<int64_t>(k * 37),
                                          ss[v].speed_radps, &truth, &objects);
      Fnv1a64 image;
      image.add_bytes(f.yuv.data(), f.yuv.size());
      const GoldenCase got{image.value(), truth_hash(truth, objects, blobs.render_blobs(scenes[k], viewers[k]))};
      if (print) {
        std::printf("    {0x%016llxULL, 0x%016llxULL},  // %dx%d scene %zu\n",
                    static_cast<unsigned long long>(got.image), static_cast<unsigned long long>(got.truth), res.w,
                    res.h, k);
        ++at;
        continue;
      }
      ASSERT_LT(at, kGoldenCases.size());
      const GoldenCase& want = kGoldenCases[at++];
      if (got.image != want.image || got.truth != want.truth) {
        ++mismatches;
        ADD_FAILURE() << res.w << "x" << res.h << " scene " << k << " viewer " << viewers[k] << " setting " << v
                      << (got.image != want.image ? ": image differs" : "")
                      << (got.truth != want.truth ? ": truth differs" : "");
      }
    }
  }
  if (!print) {
    EXPECT_EQ(at, kGoldenCases.size());
    EXPECT_EQ(mismatches, 0);
  }
}

}  // namespace
}  // namespace legged::worldsim
