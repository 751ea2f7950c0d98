// Google Benchmark for object recognition (robot/perception) on images the
// world's image camera renders (tools/frames' view sampler, seed 77, 88x60,
// classified with the build's default colour table), so the blobs are a
// real frame's, clutter and robots included:
//   - BM_Perceive: perceive() on pre-formed blobs (beacons, goals, ball,
//     robots), per frame;
//   - BM_RecogniseRobots: the Robot Recognition Algorithm alone, both
//     teams, on frames that show some uniform;
//   - BM_VisionAndRecognition: classification + blob formation +
//     perceive(), the robot's whole per-frame vision.
//
//   recognition_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "common/config/config_paths.h"
#include "common/core/rng.h"
#include "robot/perception/camera_view.h"
#include "robot/perception/perceive.h"
#include "robot/perception/robots/recognise_robots.h"
#include "robot/perception/robots/robot_distance_file.h"
#include "robot/vision/default_colour_table.h"
#include "robot/vision/frame_vision.h"
#include "tools/frames/scene_sampler.h"
#include "worldsim/camera/image_camera.h"

namespace legged {
namespace {

constexpr uint64_t kViewStreamBase = 0x0F7A3E00ULL;  // render_frames' sampler streams
constexpr int kViews = 200;

struct View {
  worldsim::YuvFrame frame;
  BlobList blobs;
  robot::JointAngles head;
  bool has_uniform = false;
};

struct Data {
  FieldModel field = *FieldModel::load(config_dir() + "/field.yaml");
  RobotModel model = *RobotModel::load(config_dir() + "/robot.yaml");
  std::shared_ptr<const robot::vision::ColourTable> table =
      *robot::vision::load_colour_table(robot::vision::default_colour_table_path());
  robot::RobotDistanceFit robot_distance = *robot::load_robot_distance(robot::robot_distance_path(config_dir()));
  std::vector<View> views;

  Data() {
    const worldsim::ImageCamera camera(field, model);
    robot::vision::FrameVision vision(table);
    for (int i = 0; i < kViews; ++i) {
      RngStream rng(77, kViewStreamBase + static_cast<uint64_t>(i));
      const tools::SampledView v = tools::sample_view(field, model, &rng);
      View out;
      out.frame = camera.render(v.scene, v.viewer, 77, i, v.angular_speed_radps);
      out.blobs = vision.process({out.frame.yuv.data(), out.frame.width, out.frame.height});
      out.head.head_tilt_rad = v.scene.robots[v.viewer].head_tilt_rad;
      out.head.head_pan_rad = v.scene.robots[v.viewer].head_pan_rad;
      for (const Blob& b : out.blobs) {
        out.has_uniform = out.has_uniform || b.colour == ColourClass::kRobotRed || b.colour == ColourClass::kRobotBlue;
      }
      views.push_back(std::move(out));
    }
  }
};

const Data& data() {
  static const Data d;
  return d;
}

void BM_Perceive(benchmark::State& state) {
  const Data& d = data();
  size_t i = 0, robots = 0;
  for (auto _ : state) {
    const View& v = d.views[i++ % d.views.size()];
    const robot::Percepts p = robot::perceive(v.blobs, v.head, d.model, d.field, d.robot_distance);
    robots += p.robots.size();
    benchmark::DoNotOptimize(p);
  }
  state.counters["robots_per_frame"] = benchmark::Counter(static_cast<double>(robots), benchmark::Counter::kAvgIterations);
}

void BM_RecogniseRobots(benchmark::State& state) {
  const Data& d = data();
  std::vector<const View*> with_uniform;
  for (const View& v : d.views) {
    if (v.has_uniform) with_uniform.push_back(&v);
  }
  const robot::RobotRecognitionParams params = robot::robot_recognition_params(d.robot_distance);
  size_t i = 0, robots = 0;
  for (auto _ : state) {
    const View& v = *with_uniform[i++ % with_uniform.size()];
    const robot::CameraView view(d.model, v.head.head_tilt_rad, v.head.head_pan_rad);
    for (TeamColour t : {TeamColour::kRed, TeamColour::kBlue}) {
      const auto r = robot::recognise_robot(v.blobs, t, d.model.ir.no_target_m, view, d.model, params);
      robots += r ? 1 : 0;
      benchmark::DoNotOptimize(r);
    }
  }
  state.counters["frames_with_uniform"] = static_cast<double>(with_uniform.size());
  state.counters["robots_per_frame"] = benchmark::Counter(static_cast<double>(robots), benchmark::Counter::kAvgIterations);
}

void BM_VisionAndRecognition(benchmark::State& state) {
  const Data& d = data();
  robot::vision::FrameVision vision(d.table);
  size_t i = 0;
  for (auto _ : state) {
    const View& v = d.views[i++ % d.views.size()];
    const BlobList& blobs = vision.process({v.frame.yuv.data(), v.frame.width, v.frame.height});
    const robot::Percepts p = robot::perceive(blobs, v.head, d.model, d.field, d.robot_distance);
    benchmark::DoNotOptimize(p);
  }
}

BENCHMARK(BM_Perceive);
BENCHMARK(BM_RecogniseRobots);
BENCHMARK(BM_VisionAndRecognition);

}  // namespace
}  // namespace legged

BENCHMARK_MAIN();
