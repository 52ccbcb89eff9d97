#include "actors/sim/float_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace lsnav::actors::sim {
namespace {

// Bit for bit, so that -0 and +0 must come out in std::sort's places too.
void ExpectSameBits(const std::vector<float>& a, const std::vector<float>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::signbit(a[i]), std::signbit(b[i])) << "at " << i;
    ASSERT_EQ(a[i], b[i]) << "at " << i;
  }
}

TEST(SortFloats, OrdersAMillionNormalDrawsAsStdSortDoes) {
  std::vector<float> values(1 << 20);
  std::mt19937_64 rng(7);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : values) v = normal(rng);
  std::vector<float> expected = values;
  std::sort(expected.begin(), expected.end());
  SortFloats(&values);
  ExpectSameBits(values, expected);
}

TEST(SortFloats, OrdersEveryKindOfFiniteAndInfiniteValue) {
  using limits = std::numeric_limits<float>;
  std::vector<float> values = {3.5f, -0.0f, limits::infinity(), -limits::denorm_min(), 1e-40f, -limits::max(),
                               limits::max(), -limits::infinity(), 0.0f, limits::min(), -2.25f, 3.5f, -1e-40f};
  std::vector<float> expected = {-limits::infinity(), -limits::max(), -2.25f, -1e-40f, -limits::denorm_min(),
                                 -0.0f, 0.0f, 1e-40f, limits::min(), 3.5f, 3.5f, limits::max(), limits::infinity()};
  SortFloats(&values);
  ExpectSameBits(values, expected);
  std::vector<float> none;
  SortFloats(&none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace lsnav::actors::sim
