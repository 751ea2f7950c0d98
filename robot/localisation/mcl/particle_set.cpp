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

ClusterEstimate best_cluster(const std::vector<Particle>& particles, double half_length_m, double half_width_m,
                             const ClusterParams& params) {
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
  const auto best = std::max_element(cells.begin(), cells.end(),
                                     [](const WeightedMean& a, const WeightedMean& b) { return a.w < b.w; });
  const Pose2D seed = best->pose();

  auto in_cluster = [&](const Particle& p) {
    return std::hypot(p.x_m - seed.x_m, p.y_m - seed.y_m) <= params.radius_m &&
           std::abs(normalize_angle_rad(p.heading_rad - seed.heading_rad)) <= params.heading_window_rad;
  };
  WeightedMean cluster;
  for (const Particle& p : particles) {
    if (in_cluster(p)) cluster.add(p);
  }
  if (cluster.w <= 0) cluster = *best;  // guard: fall back to the densest cell alone
  out.pose = cluster.pose();
  double sq = 0;
  for (const Particle& p : particles) {
    if (in_cluster(p)) sq += p.weight * (std::pow(p.x_m - out.pose.x_m, 2) + std::pow(p.y_m - out.pose.y_m, 2));
  }
  out.weight_fraction = cluster.w / total;
  out.spread_m = std::sqrt(sq / cluster.w);
  out.confidence =
      std::clamp(1000.0 * out.weight_fraction * std::exp(-out.spread_m / params.confidence_spread_m), 0.0, 1000.0);
  return out;
}

}  // namespace legged::robot::localisation
