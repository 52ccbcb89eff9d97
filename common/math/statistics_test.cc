#include "common/math/statistics.h"

#include <gtest/gtest.h>

namespace lsnav::common {
namespace {

TEST(Statistics, QuantileIsTheValueAtRankFloorQN) {
  const std::vector<double> v = {5, 1, 4, 2, 3};  // sorted: 1 2 3 4 5
  EXPECT_EQ(Quantile(v, 0.0), 1);
  EXPECT_EQ(Quantile(v, 0.5), 3);   // rank 2
  EXPECT_EQ(Quantile(v, 0.99), 5);  // rank 4
  EXPECT_EQ(Quantile(v, 1.0), 5);   // clamped to the last rank
  EXPECT_EQ(Median({4, 1, 3, 2}), 3);  // rank 2 of 4
  EXPECT_EQ(Quantile({}, 0.5), 0);
}

}  // namespace
}  // namespace lsnav::common
