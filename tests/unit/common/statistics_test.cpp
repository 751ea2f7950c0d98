#include "common/core/statistics.h"

#include <gtest/gtest.h>

namespace legged {
namespace {

TEST(Statistics, EmptySamplesHaveNoSummary) {
  EXPECT_FALSE(mean({}).has_value());
  EXPECT_FALSE(median({}).has_value());
  EXPECT_FALSE(percentile_nearest_rank({}, 0.5).has_value());
}

TEST(Statistics, MedianOfOddAndEvenCountsInAnyOrder) {
  EXPECT_DOUBLE_EQ(*median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(*median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(*median({7.0}), 7.0);
}

TEST(Statistics, MeanIsTheArithmeticMean) { EXPECT_DOUBLE_EQ(*mean({1.0, 2.0, 6.0}), 3.0); }

TEST(Statistics, NearestRankPercentiles) {
  const std::vector<double> v{15, 20, 35, 40, 50};  // the textbook example
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 0.05), 15.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 0.30), 20.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 0.40), 20.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 0.50), 35.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 1.00), 50.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 0.0), 15.0);
  EXPECT_DOUBLE_EQ(*percentile_nearest_rank(v, 7.0), 50.0);  // clamped
}

}  // namespace
}  // namespace legged
