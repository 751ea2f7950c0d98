// Google Benchmark for the onboard vision core (robot/vision): colour
// classification, blob formation, and both together, at the camera's
// 88x60 and 176x120 and at 640x480, on synthetic but realistic images (a
// wall band, carpet, a beacon, a goal, a ball, a robot patch, and 2% noise).
// Each reports ns_per_px (a rate counter inverted: seconds per pixel).
// The baseline (OpenCV): for each colour present, a
// mask (cv::compare) and cv::connectedComponentsWithStats, 4-connected,
// single-threaded like the robot's cycle.
//
//   vision_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "common/core/rng.h"
#include "robot/vision/blob_former.h"
#include "robot/vision/classifier.h"
#include "robot/vision/colour_table.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace legged::robot::vision {
namespace {

struct Yuv {
  int y, u, v;
};
// A typical <Y,U,V> per class (index = ColourClass value; 0 is untrained).
constexpr std::array<Yuv, kColourClassCount> kTypical = {{{128, 128, 128},
                                                          {150, 90, 190},
                                                          {70, 170, 100},
                                                          {170, 60, 150},
                                                          {160, 130, 180},
                                                          {110, 110, 90},
                                                          {90, 100, 110},
                                                          {30, 120, 170},
                                                          {25, 160, 115},
                                                          {230, 125, 130}}};

struct Frame {
  int width = 0, height = 0;
  std::vector<ColourClass> labels;  // the truth the YUV image was made from
  std::vector<uint8_t> yuv;
};

void fill_rect(Frame& f, double x0, double y0, double x1, double y1, ColourClass c) {
  const int ax = std::max(0, static_cast<int>(x0 * f.width)), bx = std::min(f.width, static_cast<int>(x1 * f.width));
  const int ay = std::max(0, static_cast<int>(y0 * f.height)), by = std::min(f.height, static_cast<int>(y1 * f.height));
  for (int y = ay; y < by; ++y) {
    for (int x = ax; x < bx; ++x) f.labels[static_cast<size_t>(y) * f.width + x] = c;
  }
}

void fill_ellipse(Frame& f, double cx, double cy, double r, ColourClass c) {
  const double px = cx * f.width, py = cy * f.height, pr = r * f.height;
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      const double dx = x + 0.5 - px, dy = y + 0.5 - py;
      if (dx * dx + dy * dy <= pr * pr) f.labels[static_cast<size_t>(y) * f.width + x] = c;
    }
  }
}

// A match-like view, proportions independent of the resolution.
Frame make_frame(int w, int h, uint64_t seed) {
  Frame f;
  f.width = w;
  f.height = h;
  f.labels.assign(static_cast<size_t>(w) * h, ColourClass::kFieldGreen);
  fill_rect(f, 0, 0, 1, 0.25, ColourClass::kUnclassified);  // crowd, beyond the wall
  fill_rect(f, 0, 0.25, 1, 0.35, ColourClass::kWhite);
  fill_rect(f, 0.08, 0.02, 0.2, 0.14, ColourClass::kPink);  // beacon
  fill_rect(f, 0.08, 0.14, 0.2, 0.26, ColourClass::kYellow);
  fill_rect(f, 0.08, 0.26, 0.2, 0.35, ColourClass::kWhite);
  fill_rect(f, 0.55, 0.12, 0.9, 0.38, ColourClass::kBlue);  // goal
  fill_rect(f, 0.3, 0.45, 0.45, 0.7, ColourClass::kRobotRed);
  fill_ellipse(f, 0.62, 0.75, 0.12, ColourClass::kOrange);
  RngStream rng(seed, 1);
  for (auto& l : f.labels) {
    if (rng.bernoulli(0.02)) l = static_cast<ColourClass>(rng.below(kColourClassCount));
  }
  f.yuv.resize(f.labels.size() * 3);
  for (size_t i = 0; i < f.labels.size(); ++i) {
    const Yuv& t = kTypical[static_cast<size_t>(f.labels[i])];
    const int jitter[3] = {static_cast<int>(rng.below(9)) - 4, static_cast<int>(rng.below(9)) - 4,
                           static_cast<int>(rng.below(9)) - 4};
    f.yuv[3 * i] = static_cast<uint8_t>(std::clamp(t.y + 2 * jitter[0], 0, 255));
    f.yuv[3 * i + 1] = static_cast<uint8_t>(std::clamp(t.u + jitter[1], 0, 255));
    f.yuv[3 * i + 2] = static_cast<uint8_t>(std::clamp(t.v + jitter[2], 0, 255));
  }
  return f;
}

// Trains each class's typical chroma +-6 in the planes its brightness +-10 spans.
ColourTable make_table() {
  ColourTable t;
  for (int c = 1; c < kColourClassCount; ++c) {
    const Yuv& k = kTypical[c];
    const int p0 = t.plane_of(static_cast<uint8_t>(std::max(0, k.y - 10)));
    const int p1 = t.plane_of(static_cast<uint8_t>(std::min(255, k.y + 10)));
    for (int p = p0; p <= p1; ++p) {
      t.fill(p, static_cast<uint8_t>(k.u - 6), static_cast<uint8_t>(k.u + 6), static_cast<uint8_t>(k.v - 6),
             static_cast<uint8_t>(k.v + 6), static_cast<ColourClass>(c));
    }
  }
  return t;
}

void set_per_pixel(benchmark::State& state, const Frame& f) {
  const double px = static_cast<double>(f.labels.size());
  state.counters["ns_per_px"] =
      benchmark::Counter(px * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * f.labels.size()));
}

void BM_Classify(benchmark::State& state) {
  const Frame f = make_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  const ColourTable table = make_table();
  std::vector<ColourClass> labels(f.labels.size());
  for (auto _ : state) {
    classify_image(table, {f.yuv.data(), f.width, f.height}, labels.data());
    benchmark::DoNotOptimize(labels.data());
    benchmark::ClobberMemory();
  }
  set_per_pixel(state, f);
}

void BM_FormBlobs(benchmark::State& state) {
  const Frame f = make_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  BlobFormer former;
  size_t blobs = 0;
  for (auto _ : state) {
    blobs = former.form({f.labels.data(), f.width, f.height}).size();
    benchmark::DoNotOptimize(blobs);
  }
  set_per_pixel(state, f);
  state.counters["blobs"] = static_cast<double>(blobs);
  state.counters["runs"] = static_cast<double>(former.last_run_count());
}

void BM_VisionStack(benchmark::State& state) {
  const Frame f = make_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  const ColourTable table = make_table();
  std::vector<ColourClass> labels(f.labels.size());
  BlobFormer former;
  size_t blobs = 0;
  for (auto _ : state) {
    classify_image(table, {f.yuv.data(), f.width, f.height}, labels.data());
    blobs = former.form({labels.data(), f.width, f.height}).size();
    benchmark::DoNotOptimize(blobs);
  }
  set_per_pixel(state, f);
  state.counters["blobs"] = static_cast<double>(blobs);
}

void BM_OpenCvPerColour(benchmark::State& state) {
  cv::setNumThreads(1);
  const Frame f = make_frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 1);
  const cv::Mat labels(f.height, f.width, CV_8UC1, const_cast<ColourClass*>(f.labels.data()));
  std::vector<int> present;
  for (int c = 1; c < kColourClassCount; ++c) {
    if (std::find(f.labels.begin(), f.labels.end(), static_cast<ColourClass>(c)) != f.labels.end()) {
      present.push_back(c);
    }
  }
  cv::Mat mask, ids, stats, centroids;
  int components = 0;
  for (auto _ : state) {
    components = 0;
    for (int c : present) {
      cv::compare(labels, c, mask, cv::CMP_EQ);
      components += cv::connectedComponentsWithStats(mask, ids, stats, centroids, 4, CV_32S) - 1;
    }
    benchmark::DoNotOptimize(components);
  }
  set_per_pixel(state, f);
  state.counters["blobs"] = components;
  state.counters["colours"] = static_cast<double>(present.size());
}

void sizes(benchmark::internal::Benchmark* b) { b->Args({88, 60})->Args({176, 120})->Args({640, 480}); }

BENCHMARK(BM_Classify)->Apply(sizes);
BENCHMARK(BM_FormBlobs)->Apply(sizes);
BENCHMARK(BM_VisionStack)->Apply(sizes);
BENCHMARK(BM_OpenCvPerColour)->Apply(sizes);

}  // namespace
}  // namespace legged::robot::vision

BENCHMARK_MAIN();
