// Seeded random streams. Every random draw in the system comes from an
// RngStream derived from the match seed and an entity id (DESIGN section 4),
// so the same seed gives the same match. The generator (xoshiro256**, seeded
// through SplitMix64) and the distributions are implemented here rather than
// taken from <random>, whose distributions differ between standard
// libraries.
#pragma once

#include <cmath>
#include <cstdint>

namespace legged {

// Stream ids of the entities that draw random numbers.
enum class RngEntity : uint64_t {
  kWorld = 1,
  kWorldCamera = 2,
  kReferee = 3,
  kRobotBase = 100,   // + robot wire id
  kTournament = 200,
};

class RngStream {
 public:
  RngStream(uint64_t seed, uint64_t stream_id) {
    uint64_t sm = seed ^ (0x9E3779B97F4A7C15ULL * (stream_id + 1));
    for (auto& s : s_) s = splitmix64(sm);
  }
  RngStream(uint64_t seed, RngEntity entity, uint64_t offset = 0)
      : RngStream(seed, static_cast<uint64_t>(entity) + offset) {}

  uint64_t next_u64() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0.
  uint64_t below(uint64_t n) { return next_u64() % n; }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by Box-Muller (no cached second value: draws stay aligned).
  double normal(double mean = 0.0, double stddev = 1.0) {
    double u1 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    const double u2 = uniform();
    return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  uint64_t s_[4];
};

}  // namespace legged
