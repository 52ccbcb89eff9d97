#include "actors/actor/greedy_q_policy.h"

#include <algorithm>

namespace lsnav::actors {

GreedyQPolicy::GreedyQPolicy(const common::NetworkLayout& layout, const std::vector<float>& weights, double epsilon,
                             uint64_t seed)
    : network_(layout, weights), state_(network_.InitialState()), q_(layout.options().num_actions()),
      epsilon_(epsilon), rng_(seed) {}

void GreedyQPolicy::Reset() { state_ = network_.InitialState(); }

int GreedyQPolicy::Act(const std::vector<float>& observation) {
  network_.Forward(observation.data(), &state_, q_.data());  // the state advances on every step
  if (epsilon_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < epsilon_) {
    return std::uniform_int_distribution<int>(0, static_cast<int>(q_.size()) - 1)(rng_);
  }
  return static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());
}

}  // namespace lsnav::actors
