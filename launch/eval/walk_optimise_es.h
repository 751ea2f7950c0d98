// The (1+1) evolution strategy with the 1/5th success rule (Rechenberg;
// Kern et al. 2004, "Learning probability distributions in continuous
// evolutionary algorithms"): a derivative-free, seeded minimiser over a
// box, behind `legged walk-optimise`.
//
// REQUIRES: an objective f(x) (smaller is better; std::nullopt marks an
//           infeasible x, which is never accepted), a feasible start x0
//           inside [lower, upper], an evaluation budget and a seed.
// PROVIDES: minimise_one_plus_one(): the best x found and its value, and
//           the history of accepted improvements.
//
// METHOD. One parent x with value f(x) and a step size sigma (a fraction
// of each dimension's range, the same for all). Each evaluation draws a
// child x' = x + sigma * (upper - lower) * N(0, I) from RngStream(seed,
// kOptimiserStream), clamped into the box. If f(x') <= f(x) the child
// replaces the parent and sigma grows by exp(1/3), otherwise sigma shrinks
// by exp(-1/12): it settles where about 1 child in 5 succeeds. sigma stays
// within [sigma_min, sigma_max]. The first evaluation is x0 itself.
// Deterministic: the same objective, start, budget and seed give the same
// result.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace legged::eval {

constexpr uint64_t kOptimiserStream = 300;  // RngStream id (above RngEntity's)

struct EsSettings {
  int evaluations = 100;       // objective calls, x0 included
  double sigma0 = 0.15;        // initial step, fraction of each range
  double sigma_min = 1e-4;
  double sigma_max = 0.5;
  uint64_t seed = 1;
};

struct EsStep {
  int evaluation = 0;          // 1-based index of the call that improved
  double value = 0.0;
  std::vector<double> x;
};

struct EsResult {
  std::vector<double> best_x;
  double best_value = 0.0;
  int evaluations = 0;
  int feasible = 0;            // evaluations with a value
  std::vector<EsStep> improvements;
};

using Objective = std::function<std::optional<double>(const std::vector<double>&)>;
// Called after every evaluation: (evaluations so far, best value so far).
using EsProgress = std::function<void(int, double)>;

// x0 must be feasible (f(x0) has a value); if it is not, the result holds
// x0 with evaluations 1 and feasible 0.
EsResult minimise_one_plus_one(const Objective& f, const std::vector<double>& x0, const std::vector<double>& lower,
                               const std::vector<double>& upper, const EsSettings& settings,
                               const EsProgress& progress = nullptr);

}  // namespace legged::eval
