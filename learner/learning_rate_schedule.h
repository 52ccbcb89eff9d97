#pragma once

#include <algorithm>
#include <cstdint>

#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

// The learner's step size after a number of updates: `learning_rate` falling linearly to
// `final_learning_rate` over the first `learning_rate_decay_updates`, then held there
// (0 updates: constant). Annealing is there so that the snapshot a run ends on, the one
// it is judged by, is not one draw from a policy still swinging at the full step size.
class LearningRateSchedule {
 public:
  explicit LearningRateSchedule(const proto::LearnerOptions& options)
      : initial_(options.learning_rate()),
        final_(options.final_learning_rate()),
        decay_updates_(options.learning_rate_decay_updates()) {}

  double At(int64_t updates) const {
    if (decay_updates_ <= 0) return initial_;
    const double done = std::clamp(static_cast<double>(updates) / decay_updates_, 0.0, 1.0);
    return initial_ + done * (final_ - initial_);
  }

 private:
  double initial_;
  double final_;
  int64_t decay_updates_;
};

}  // namespace lsnav::learner
