#include "tools/colour_trainer/trainer.h"

#include <algorithm>
#include <cmath>

#include "robot/vision/classifier.h"

namespace legged::tools {

using robot::vision::ColourTable;

namespace {

constexpr size_t kCells = ColourTable::kPlaneCells;

struct Point {
  int u, v;
};

int64_t cross(const Point& o, const Point& a, const Point& b) {
  return static_cast<int64_t>(a.u - o.u) * (b.v - o.v) - static_cast<int64_t>(a.v - o.v) * (b.u - o.u);
}

// Andrew's monotone chain; counter-clockwise, no collinear points.
std::vector<Point> convex_hull(std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.u != b.u ? a.u < b.u : a.v < b.v; });
  if (pts.size() < 3) return pts;
  std::vector<Point> hull(2 * pts.size());
  size_t k = 0;
  for (const Point& p : pts) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    const Point& p = pts[i - 1];
    while (k >= t && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

double segment_distance(double pu, double pv, const Point& a, const Point& b) {
  const double du = b.u - a.u, dv = b.v - a.v;
  const double len2 = du * du + dv * dv;
  double t = len2 > 0 ? ((pu - a.u) * du + (pv - a.v) * dv) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(pu - (a.u + t * du), pv - (a.v + t * dv));
}

// Each cell's count replaced by the largest within `radius` cells (a square
// of side 2 radius + 1 in <U,V>): background seen next to a cell counts
// as seen in it.
std::vector<uint32_t> dilate(const std::vector<uint32_t>& h, int radius) {
  std::vector<uint32_t> rows(kCells, 0), out(kCells, 0);
  for (int u = 0; u < 256; ++u) {
    for (int v = 0; v < 256; ++v) {
      uint32_t m = 0;
      for (int dv = std::max(0, v - radius); dv <= std::min(255, v + radius); ++dv) m = std::max(m, h[(u << 8) + dv]);
      rows[(u << 8) + v] = m;
    }
  }
  for (int u = 0; u < 256; ++u) {
    for (int v = 0; v < 256; ++v) {
      uint32_t m = 0;
      for (int du = std::max(0, u - radius); du <= std::min(255, u + radius); ++du) m = std::max(m, rows[(du << 8) + v]);
      out[(u << 8) + v] = m;
    }
  }
  return out;
}

// Marks every cell of the hull grown by `margin` in `claims` with `bit`.
void rasterise(const std::vector<Point>& hull, double margin, uint16_t bit, std::vector<uint16_t>* claims) {
  int u0 = 255, u1 = 0, v0 = 255, v1 = 0;
  for (const Point& p : hull) {
    u0 = std::min(u0, p.u);
    u1 = std::max(u1, p.u);
    v0 = std::min(v0, p.v);
    v1 = std::max(v1, p.v);
  }
  const int grow = static_cast<int>(std::ceil(margin));
  u0 = std::max(0, u0 - grow);
  v0 = std::max(0, v0 - grow);
  u1 = std::min(255, u1 + grow);
  v1 = std::min(255, v1 + grow);
  // Outward-facing edge lines: inside iff n.(p - a) <= margin for every edge.
  struct Edge {
    double nu, nv, c;
  };
  std::vector<Edge> edges;
  if (hull.size() >= 3) {
    for (size_t k = 0; k < hull.size(); ++k) {
      const Point& a = hull[k];
      const Point& b = hull[(k + 1) % hull.size()];
      const double du = b.u - a.u, dv = b.v - a.v, len = std::hypot(du, dv);
      edges.push_back({dv / len, -du / len, (dv * a.u - du * a.v) / len});
    }
  }
  for (int u = u0; u <= u1; ++u) {
    for (int v = v0; v <= v1; ++v) {
      bool inside = true;
      if (hull.size() >= 3) {
        for (const Edge& e : edges) {
          if (e.nu * u + e.nv * v - e.c > margin) {
            inside = false;
            break;
          }
        }
      } else {
        const Point& a = hull[0];
        const Point& b = hull.size() == 2 ? hull[1] : hull[0];
        inside = segment_distance(u, v, a, b) <= margin;
      }
      if (inside) (*claims)[(static_cast<size_t>(u) << 8) + v] |= bit;
    }
  }
}

// Median of a 256-bin marginal histogram.
int median_of(const std::array<uint64_t, 256>& h, uint64_t n) {
  uint64_t acc = 0;
  for (int k = 0; k < 256; ++k) {
    acc += h[k];
    if (2 * acc >= n) return k;
  }
  return 255;
}

}  // namespace

TrainingPixels::TrainingPixels(const std::vector<int>& boundaries) : boundaries_(boundaries) {
  int plane = 0;
  for (int y = 0; y < 256; ++y) {
    while (plane + 2 < static_cast<int>(boundaries_.size()) && y >= boundaries_[plane + 1]) ++plane;
    plane_of_y_[y] = static_cast<uint8_t>(plane);
  }
  hist_.resize(static_cast<size_t>(plane_count()) * kColourClassCount);
}

void TrainingPixels::add(const uint8_t* yuv, const ColourClass* labels, size_t n, uint32_t weight) {
  for (size_t k = 0; k < n; ++k, yuv += 3) {
    const size_t slot = static_cast<size_t>(plane_of_y_[yuv[0]]) * kColourClassCount + static_cast<size_t>(labels[k]);
    auto& h = hist_[slot];
    if (!h) h = std::make_unique<std::vector<uint32_t>>(kCells, 0);
    (*h)[(static_cast<size_t>(yuv[1]) << 8) + yuv[2]] += weight;
  }
  pixels_ += n * weight;
}

Expected<ColourTable> fill_unclassified_cells(const ColourTable& measured, const ColourTable& grown) {
  if (measured.plane_boundaries() != grown.plane_boundaries()) {
    return Status::Error("trainer: the measured and the grown tables have other planes");
  }
  ColourTable out = measured;
  for (int p = 0; p < out.plane_count(); ++p) {
    for (int u = 0; u < ColourTable::kUvCells; ++u) {
      for (int v = 0; v < ColourTable::kUvCells; ++v) {
        const auto uu = static_cast<uint8_t>(u), vv = static_cast<uint8_t>(v);
        if (out.at(p, uu, vv) == ColourClass::kUnclassified) out.set(p, uu, vv, grown.at(p, uu, vv));
      }
    }
  }
  return out;
}

std::string light_growth_problem(const LightGrowth& growth) {
  for (double k : growth.factors) {
    if (!(k > 0.0 && k < 1.0)) return "light factor " + std::to_string(k) + " is not in (0, 1)";
  }
  if (growth.chroma_samples < 2) return "chroma samples must be at least 2";
  return "";
}

void add_with_light_growth(TrainingPixels* pixels, const uint8_t* yuv, const ColourClass* labels, size_t n,
                           const LightGrowth& growth) {
  pixels->add(yuv, labels, n, static_cast<uint32_t>(growth.chroma_samples));
  std::vector<uint8_t> dim(3 * n);
  for (double k : growth.factors) {
    for (int i = 0; i < growth.chroma_samples; ++i) {
      const double s = k + (1.0 - k) * i / (growth.chroma_samples - 1);
      for (size_t p = 0; p < n; ++p) {
        const uint8_t* in = yuv + 3 * p;
        uint8_t* out = dim.data() + 3 * p;
        out[0] = static_cast<uint8_t>(std::lround(k * in[0]));
        out[1] = static_cast<uint8_t>(std::clamp(std::lround(128.0 + s * (in[1] - 128.0)), 0L, 255L));
        out[2] = static_cast<uint8_t>(std::clamp(std::lround(128.0 + s * (in[2] - 128.0)), 0L, 255L));
      }
      pixels->add(dim.data(), labels, n);
    }
  }
}

Expected<ColourTable> train_colour_table(const TrainingPixels& pixels, const TrainerParams& params,
                                         TrainReport* report) {
  if (Status s = ColourTable::validate_boundaries(params.plane_boundaries); !s.ok()) {
    return Status::Error("trainer: " + s.message());
  }
  if (params.plane_boundaries != pixels.boundaries()) {
    return Status::Error("trainer: the pixels were accumulated with other plane boundaries");
  }
  if (!(params.outlier_fraction >= 0.0 && params.outlier_fraction < 0.5)) {
    return Status::Error("trainer: outlier fraction must be in [0, 0.5)");
  }
  if (!(params.margin >= 0.0 && params.margin <= 32.0)) return Status::Error("trainer: margin must be in [0, 32]");
  auto created = ColourTable::create(params.plane_boundaries);
  if (!created.ok()) return Status::Error("trainer: " + created.status().message());
  ColourTable table = std::move(created.value());
  TrainReport rep;
  std::vector<uint16_t> claims(kCells);
  struct Cell {
    double d;
    uint32_t count;
    Point p;
  };
  std::vector<Cell> cells;
  for (int plane = 0; plane < pixels.plane_count(); ++plane) {
    std::fill(claims.begin(), claims.end(), 0);
    for (int ci = 1; ci < kColourClassCount; ++ci) {
      const std::vector<uint32_t>* h = pixels.histogram(plane, static_cast<ColourClass>(ci));
      if (h == nullptr) continue;
      std::array<uint64_t, 256> hu{}, hv{};
      uint64_t n = 0;
      for (size_t k = 0; k < kCells; ++k) {
        const uint32_t c = (*h)[k];
        if (c == 0) continue;
        hu[k >> 8] += c;
        hv[k & 255] += c;
        n += c;
      }
      if (n < static_cast<uint64_t>(params.min_pixels)) continue;
      const int cu = median_of(hu, n), cv = median_of(hv, n);
      cells.clear();
      for (size_t k = 0; k < kCells; ++k) {
        const uint32_t c = (*h)[k];
        if (c == 0) continue;
        const Point p{static_cast<int>(k >> 8), static_cast<int>(k & 255)};
        cells.push_back({std::hypot(p.u - cu, p.v - cv), c, p});
      }
      std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.d < b.d; });
      const auto keep_target = static_cast<uint64_t>(std::ceil((1.0 - params.outlier_fraction) * n));
      std::vector<Point> kept;
      uint64_t acc = 0;
      for (const Cell& c : cells) {
        if (acc >= keep_target) break;
        kept.push_back(c.p);
        acc += c.count;
      }
      rep.pixels_rejected_outlier += n - acc;
      rasterise(convex_hull(std::move(kept)), params.margin, static_cast<uint16_t>(1u << ci), &claims);
      ++rep.polygons;
    }
    const std::vector<uint32_t>* background = pixels.histogram(plane, ColourClass::kUnclassified);
    std::vector<uint32_t> near_background;
    if (background != nullptr && params.negative_margin > 0) {
      near_background = dilate(*background, params.negative_margin);
      background = &near_background;
    }
    for (size_t k = 0; k < kCells; ++k) {
      const uint16_t m = claims[k];
      if (m == 0) continue;
      if ((m & (m - 1)) != 0) {
        ++rep.cells_dropped_overlap;
        continue;
      }
      int ci = 0;
      while ((m >> ci) != 1) ++ci;
      if (params.negative_evidence && background != nullptr) {
        const std::vector<uint32_t>* own = pixels.histogram(plane, static_cast<ColourClass>(ci));
        if ((*background)[k] > (*own)[k]) {
          ++rep.cells_cleared_negative;
          continue;
        }
      }
      table.set(plane, static_cast<uint8_t>(k >> 8), static_cast<uint8_t>(k & 255), static_cast<ColourClass>(ci));
      ++rep.cells_classified;
    }
  }
  if (report != nullptr) *report = rep;
  return table;
}

void Accuracy::add(const Accuracy& o) {
  for (int t = 0; t < kColourClassCount; ++t) {
    total[t] += o.total[t];
    correct[t] += o.correct[t];
    for (int c = 0; c < kColourClassCount; ++c) confusion[t][c] += o.confusion[t][c];
  }
}

uint64_t Accuracy::pixels() const {
  uint64_t n = 0;
  for (uint64_t t : total) n += t;
  return n;
}

double Accuracy::overall() const {
  uint64_t ok = 0;
  for (uint64_t c : correct) ok += c;
  const uint64_t n = pixels();
  return n == 0 ? 1.0 : static_cast<double>(ok) / static_cast<double>(n);
}

double Accuracy::of_class(ColourClass c) const {
  const auto i = static_cast<size_t>(c);
  return total[i] == 0 ? 1.0 : static_cast<double>(correct[i]) / static_cast<double>(total[i]);
}

double Accuracy::of_colours() const {
  uint64_t ok = 0, n = 0;
  for (int t = 1; t < kColourClassCount; ++t) {
    ok += correct[t];
    n += total[t];
  }
  return n == 0 ? 1.0 : static_cast<double>(ok) / static_cast<double>(n);
}

Accuracy score_image(const ColourTable& table, const uint8_t* yuv, const ColourClass* truth, int width, int height) {
  const robot::vision::YuvImageView view{yuv, width, height};
  std::vector<ColourClass> got;
  robot::vision::classify_image(table, view, &got);
  Accuracy a;
  for (size_t k = 0; k < got.size(); ++k) {
    const auto t = static_cast<size_t>(truth[k]), c = static_cast<size_t>(got[k]);
    ++a.total[t];
    a.correct[t] += t == c;
    ++a.confusion[t][c];
  }
  return a;
}

}  // namespace legged::tools
