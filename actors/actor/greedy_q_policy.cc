#include "actors/actor/greedy_q_policy.h"

#include <algorithm>

namespace lsnav::actors {

GreedyQPolicy::GreedyQPolicy(const common::NetworkLayout& layout, const std::vector<float>& weights)
    : network_(layout, weights), state_(network_.InitialState()), q_(layout.options().num_actions()) {}

void GreedyQPolicy::Reset() { state_ = network_.InitialState(); }

int GreedyQPolicy::Act(const std::vector<float>& observation) {
  network_.Forward(observation.data(), &state_, q_.data());
  return static_cast<int>(std::max_element(q_.begin(), q_.end()) - q_.begin());
}

}  // namespace lsnav::actors
