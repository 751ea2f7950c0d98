// Summary statistics of a sample, one definition for every tool.
//
// Each takes the sample by value (it may reorder its copy) and returns
// nullopt for an empty sample, so the caller states what an empty sample
// reports. Pure; no allocation beyond the copy.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace legged {

inline std::optional<double> mean(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// The middle value; for an even count, the mean of the two middle values.
inline std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  const size_t n = v.size();
  std::sort(v.begin(), v.end());
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The nearest-rank percentile: the smallest value with at least a fraction
// p (clamped to 0..1) of the sample at or below it; p = 0 gives the minimum.
inline std::optional<double> percentile_nearest_rank(std::vector<double> v, double p) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size()));
  const size_t index = static_cast<size_t>(std::max(1.0, rank)) - 1;
  return v[std::min(index, v.size() - 1)];
}

}  // namespace legged
