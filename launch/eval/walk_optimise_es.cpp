#include "launch/eval/walk_optimise_es.h"

#include <algorithm>
#include <cmath>

#include "common/core/rng.h"

namespace legged::eval {

EsResult minimise_one_plus_one(const Objective& f, const std::vector<double>& x0, const std::vector<double>& lower,
                               const std::vector<double>& upper, const EsSettings& settings,
                               const EsProgress& progress) {
  const size_t n = x0.size();
  EsResult r;
  r.best_x = x0;
  const std::optional<double> v0 = f(x0);
  r.evaluations = 1;
  if (!v0) return r;
  r.feasible = 1;
  r.best_value = *v0;
  r.improvements.push_back({1, *v0, x0});
  if (progress) progress(1, r.best_value);

  RngStream rng(settings.seed, kOptimiserStream);
  const double grow = std::exp(1.0 / 3.0), shrink = std::exp(-1.0 / 12.0);
  double sigma = settings.sigma0;
  std::vector<double> child(n);
  while (r.evaluations < settings.evaluations) {
    for (size_t i = 0; i < n; ++i) {
      const double span = upper[i] - lower[i];
      child[i] = std::clamp(r.best_x[i] + sigma * span * rng.normal(), lower[i], upper[i]);
    }
    const std::optional<double> v = f(child);
    ++r.evaluations;
    if (v) ++r.feasible;
    if (v && *v <= r.best_value) {
      if (*v < r.best_value) r.improvements.push_back({r.evaluations, *v, child});
      r.best_x = child;
      r.best_value = *v;
      sigma = std::min(settings.sigma_max, sigma * grow);
    } else {
      sigma = std::max(settings.sigma_min, sigma * shrink);
    }
    if (progress) progress(r.evaluations, r.best_value);
  }
  return r;
}

}  // namespace legged::eval
