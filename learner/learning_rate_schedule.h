#pragma once

#include <algorithm>
#include <cstdint>

#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

// The learner's step size: `learning_rate` falling linearly to `final_learning_rate` over
// the first `learning_rate_decay_updates` updates, or over the first
// `learning_rate_decay_budget` of the run's budget, then held there (neither: constant).
// Annealing is there so that the snapshot a run ends on, the one it is judged by, is not
// one draw from a policy still swinging at the full step size. A share of the budget
// anneals a 5-minute and a 15-minute run alike, on a fast VM or a slow one, where a
// count of updates ends early on one and late on the other.
class LearningRateSchedule {
 public:
  explicit LearningRateSchedule(const proto::LearnerOptions& options)
      : initial_(options.learning_rate()),
        final_(options.final_learning_rate()),
        decay_updates_(options.learning_rate_decay_updates()),
        decay_budget_(options.learning_rate_decay_budget()) {}

  // `budget_spent`: the share of the run's budget used so far, in [0, 1].
  double At(int64_t updates, double budget_spent) const {
    double done = 0;
    if (decay_updates_ > 0) done = static_cast<double>(updates) / decay_updates_;
    if (decay_budget_ > 0) done = budget_spent / decay_budget_;
    return initial_ + std::clamp(done, 0.0, 1.0) * (final_ - initial_);
  }

 private:
  double initial_;
  double final_;
  int64_t decay_updates_;
  double decay_budget_;
};

}  // namespace lsnav::learner
