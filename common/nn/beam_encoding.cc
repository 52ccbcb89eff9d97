#include "common/nn/beam_encoding.h"

#include <algorithm>
#include <cmath>

namespace lsnav::common {

BeamEncoding::BeamEncoding(const proto::NetworkOptions& options)
    : encoding_(options.beam_encoding()), num_beams_(std::max(0, options.input_size() - 2)) {}

float BeamEncoding::LogRange(float x) {
  static const float floor = std::exp(-kLogSpan);
  return 1.0f + std::log(std::max(x, floor)) / kLogSpan;
}

void BeamEncoding::Apply(Eigen::Ref<Eigen::VectorXf> observation) const {
  if (identity()) return;
  for (int i = 0; i < num_beams_; ++i) observation[i] = LogRange(observation[i]);
}

}  // namespace lsnav::common
