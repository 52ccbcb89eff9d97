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

TEST(Statistics, WilsonIntervalMatchesTheScoreFormulaAndStaysInsideZeroOne) {
  const RateInterval none = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.27754, 1e-5);  // not empty at 0 hits
  const RateInterval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.72246, 1e-5);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const RateInterval eval = WilsonInterval(170, 200);  // 85% of 200 evaluation episodes
  EXPECT_NEAR(eval.low, 0.79394, 1e-5);
  EXPECT_NEAR(eval.high, 0.89286, 1e-5);
  const RateInterval no_trials = WilsonInterval(0, 0);
  EXPECT_EQ(no_trials.low, 0.0);
  EXPECT_EQ(no_trials.high, 1.0);
}

TEST(Statistics, DifferenceIntervalReproducesNewcombesWorkedExample) {
  // Newcombe (1998), Statistics in Medicine 17:873, example (a): 56/70 - 48/80, method 10.
  const RateInterval d = DifferenceInterval(56, 70, 48, 80);
  EXPECT_NEAR(d.low, 0.0524, 1e-4);
  EXPECT_NEAR(d.high, 0.3339, 1e-4);
  const RateInterval same = DifferenceInterval(5, 10, 5, 10);
  EXPECT_LT(same.low, 0.0);
  EXPECT_GT(same.high, 0.0);
  const RateInterval extreme = DifferenceInterval(10, 10, 0, 10);
  EXPECT_LE(extreme.high, 1.0);
  EXPECT_GT(extreme.low, 0.5);
}

}  // namespace
}  // namespace lsnav::common
