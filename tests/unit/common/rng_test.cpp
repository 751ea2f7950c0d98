#include "common/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace legged {
namespace {

TEST(RngStream, SameSeedAndStreamGiveTheSameSequence) {
  RngStream a(42, RngEntity::kWorld), b(42, RngEntity::kWorld);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
}

TEST(RngStream, StreamsAndSeedsDiffer) {
  RngStream a(42, RngEntity::kWorld), b(42, RngEntity::kReferee), c(43, RngEntity::kWorld);
  int same_ab = 0, same_ac = 0;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next_u64();
    same_ab += x == b.next_u64();
    same_ac += x == c.next_u64();
  }
  EXPECT_EQ(same_ab, 0);
  EXPECT_EQ(same_ac, 0);
}

TEST(RngStream, UniformAndNormalHaveTheRightMoments) {
  RngStream r(7, 1);
  double sum = 0, sum2 = 0, nsum = 0, nsum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
    const double g = r.normal(1.0, 2.0);
    nsum += g;
    nsum2 += g * g;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - 0.25, 1.0 / 12, 0.003);
  EXPECT_NEAR(nsum / n, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(nsum2 / n - (nsum / n) * (nsum / n)), 2.0, 0.02);
}

}  // namespace
}  // namespace legged
