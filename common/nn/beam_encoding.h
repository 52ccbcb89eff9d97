#pragma once

#include <Eigen/Core>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// The network's fixed first layer (proto::BeamEncoding), shared by the learner's libtorch
// model and the actors' Eigen copy so that both read a beam the same way.
class BeamEncoding {
 public:
  // LOG_RANGE clamps at e^-kLogSpan: 6 cm of a 3.5 m lidar, below its 12 cm minimum.
  static constexpr float kLogSpan = 4.0f;

  explicit BeamEncoding(const proto::NetworkOptions& options);

  bool identity() const { return encoding_ == proto::LINEAR_RANGE; }
  // The leading inputs that are beams: all but (d_g, beta).
  int num_beams() const { return num_beams_; }
  // Encodes the beams of one observation in place; (d_g, beta) pass unchanged.
  void Apply(Eigen::Ref<Eigen::VectorXf> observation) const;
  // One beam x = range / range_max under LOG_RANGE: 1 + ln(max(x, e^-4)) / 4.
  static float LogRange(float x);

 private:
  proto::BeamEncoding encoding_;
  int num_beams_;
};

}  // namespace lsnav::common
