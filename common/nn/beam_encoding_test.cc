#include "common/nn/beam_encoding.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lsnav::common {
namespace {

proto::NetworkOptions Options(proto::BeamEncoding encoding) {
  proto::NetworkOptions options;
  options.set_input_size(5);  // three beams, then (d_g, beta)
  options.set_beam_encoding(encoding);
  return options;
}

TEST(BeamEncoding, LogRangeSpansZeroToOneAndSpreadsTheNearRanges) {
  EXPECT_FLOAT_EQ(BeamEncoding::LogRange(1.0f), 1.0f);
  EXPECT_NEAR(BeamEncoding::LogRange(std::exp(-4.0f)), 0.0f, 1e-6);
  EXPECT_NEAR(BeamEncoding::LogRange(0.0f), 0.0f, 1e-6);  // below the floor: clamped, never -inf
  // 11 cm against 15 cm of a 3.5 m lidar: the linear inputs differ by 0.011, the log ones
  // by almost seven times as much; 2 m against 3 m the other way round.
  const float near = BeamEncoding::LogRange(0.15f / 3.5f) - BeamEncoding::LogRange(0.11f / 3.5f);
  const float far = BeamEncoding::LogRange(3.0f / 3.5f) - BeamEncoding::LogRange(2.0f / 3.5f);
  EXPECT_GT(near, 6 * (0.04f / 3.5f));
  EXPECT_LT(far, 1.0f / 3.5f);
}

TEST(BeamEncoding, EncodesOnlyTheBeams) {
  Eigen::VectorXf x(5);
  x << 1.0f, 0.5f, 0.0f, 0.25f, -0.5f;
  const Eigen::VectorXf linear = x;
  BeamEncoding(Options(proto::LINEAR_RANGE)).Apply(x);
  EXPECT_EQ(x, linear);

  const BeamEncoding log(Options(proto::LOG_RANGE));
  EXPECT_EQ(log.num_beams(), 3);
  log.Apply(x);
  EXPECT_FLOAT_EQ(x[0], 1.0f);
  EXPECT_FLOAT_EQ(x[1], BeamEncoding::LogRange(0.5f));
  EXPECT_NEAR(x[2], 0.0f, 1e-6);
  EXPECT_EQ(x[3], 0.25f);  // d_g
  EXPECT_EQ(x[4], -0.5f);  // beta
}

}  // namespace
}  // namespace lsnav::common
