#include "robot/localisation/mcl/particle_set.h"

#include <algorithm>
#include <cmath>

namespace legged::robot::localisation {
namespace {

struct WeightedMean {
  double w = 0, x = 0, y = 0, s = 0, c = 0;
  void add(const Particle& p) {
    w += p.weight;
    x += p.weight * p.x_m;
    y += p.weight * p.y_m;
    s += p.weight * std::sin(p.heading_rad);
    c += p.weight * std::cos(p.heading_rad);
  }
  Pose2D pose() const {
    if (w <= 0) return {};
    return {x / w, y / w, std::atan2(s, c)};
  }
};

}  // namespace

std::vector<Particle> low_variance_resample(const std::vector<Particle>& in, RngStream& rng) {
  std::vector<Particle> out;
  const size_t n = in.size();
  if (n == 0) return out;
  double total = 0;
  for (const Particle& p : in) total += p.weight;
  out.reserve(n);
  if (total <= 0) {
    out = in;
    for (Particle& p : out) p.weight = 1.0 / n;
    return out;
  }
  const double step = total / n;
  double pointer = rng.uniform() * step;
  double cumulative = in[0].weight;
  size_t i = 0;
  for (size_t m = 0; m < n; ++m) {
    while (pointer > cumulative && i + 1 < n) cumulative += in[++i].weight;
    Particle p = in[i];
    p.weight = 1.0 / n;
    out.push_back(p);
    pointer += step;
  }
  return out;
}

double effective_sample_size(const std::vector<Particle>& particles) {
  double total = 0, sq = 0;
  for (const Particle& p : particles) total += p.weight;
  if (total <= 0) return 0;
  for (const Particle& p : particles) sq += (p.weight / total) * (p.weight / total);
  return 1.0 / sq;
}

namespace {

// Headings in (-pi, pi]: their difference folds into [0, pi] without fmod
// (this runs for every particle and candidate, each frame).
double heading_gap_rad(double a_rad, double b_rad) {
  const double d = std::abs(a_rad - b_rad);
  return d > kPi ? 2.0 * kPi - d : d;
}

bool within(const Particle& p, const Pose2D& centre, const ClusterParams& params) {
  const double dx = p.x_m - centre.x_m, dy = p.y_m - centre.y_m;
  return dx * dx + dy * dy <= params.radius_m * params.radius_m &&
         heading_gap_rad(p.heading_rad, centre.heading_rad) <= params.heading_window_rad;
}

WeightedMean cluster_around(const std::vector<Particle>& particles, const Pose2D& centre, const ClusterParams& params) {
  WeightedMean m;
  for (const Particle& p : particles) {
    if (within(p, centre, params)) m.add(p);
  }
  return m;
}

struct Cluster {
  Pose2D centre;      // the particles within the window of centre...
  WeightedMean mean;  // ...and their weighted mean
};

// The cluster around a candidate, re-centred once on its own mean.
Cluster refined_cluster(const std::vector<Particle>& particles, const Pose2D& candidate, const ClusterParams& params) {
  const Cluster first{candidate, cluster_around(particles, candidate, params)};
  if (first.mean.w <= 0) return first;
  const Cluster second{first.mean.pose(), cluster_around(particles, first.mean.pose(), params)};
  return second.mean.w > 0 ? second : first;
}

}  // namespace

ClusterEstimate best_cluster(const std::vector<Particle>& particles, double half_length_m, double half_width_m,
                             const ClusterParams& params, const Pose2D* tracked) {
  ClusterEstimate out;
  if (particles.empty()) return out;
  const int nx = std::max(1, static_cast<int>(std::ceil(2 * half_length_m / params.cell_m)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2 * half_width_m / params.cell_m)));
  const int nh = std::max(1, params.heading_bins);
  auto cell_of = [&](const Particle& p) {
    const int ix = std::clamp(static_cast<int>((p.x_m + half_length_m) / params.cell_m), 0, nx - 1);
    const int iy = std::clamp(static_cast<int>((p.y_m + half_width_m) / params.cell_m), 0, ny - 1);
    const int ih = std::clamp(static_cast<int>((p.heading_rad + kPi) / (2 * kPi) * nh), 0, nh - 1);
    return (ix * ny + iy) * nh + ih;
  };
  std::vector<WeightedMean> cells(static_cast<size_t>(nx * ny * nh));
  double total = 0;
  for (const Particle& p : particles) {
    cells[cell_of(p)].add(p);
    total += p.weight;
  }
  if (total <= 0) return out;
  // The heaviest cells, heaviest first (ties: lower index, deterministic).
  std::vector<size_t> order(cells.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const size_t k = std::min(order.size(), static_cast<size_t>(std::max(1, params.candidate_cells)));
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end(),
                    [&](size_t a, size_t b) { return cells[a].w > cells[b].w || (cells[a].w == cells[b].w && a < b); });
  Cluster best = refined_cluster(particles, cells[order[0]].pose(), params);
  for (size_t c = 1; c < k && cells[order[c]].w > 0; ++c) {
    const Cluster candidate = refined_cluster(particles, cells[order[c]].pose(), params);
    if (candidate.mean.w > best.mean.w) best = candidate;
  }
  if (tracked) {
    const Cluster kept = refined_cluster(particles, *tracked, params);
    if (kept.mean.w > 0 && kept.mean.w * std::max(1.0, params.switch_ratio) >= best.mean.w) best = kept;
  }
  if (best.mean.w <= 0) best = {cells[order[0]].pose(), cells[order[0]]};  // guard: the heaviest cell alone
  out.pose = best.mean.pose();
  double sq = 0;
  for (const Particle& p : particles) {
    if (within(p, best.centre, params))
      sq += p.weight * (std::pow(p.x_m - out.pose.x_m, 2) + std::pow(p.y_m - out.pose.y_m, 2));
  }
  out.weight_fraction = best.mean.w / total;
  out.spread_m = std::sqrt(sq / best.mean.w);
  out.confidence =
      std::clamp(1000.0 * out.weight_fraction * std::exp(-out.spread_m / params.confidence_spread_m), 0.0, 1000.0);
  return out;
}

}  // namespace legged::robot::localisation
