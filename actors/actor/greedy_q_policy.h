#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "actors/env/policy.h"
#include "common/nn/eigen_q_network.h"

namespace lsnav::actors {

// A trained agent's own driving: the Eigen LSTM-DQN from flat weights, acting greedily
// (the highest Q-value), or with probability `epsilon` uniformly at random (seeded, so an
// evaluation repeats), its recurrent state carried across an episode's steps.
class GreedyQPolicy : public env::Policy {
 public:
  GreedyQPolicy(const common::NetworkLayout& layout, const std::vector<float>& weights, double epsilon = 0,
                uint64_t seed = 1);
  void Reset() override;
  int Act(const std::vector<float>& observation) override;

 private:
  common::EigenQNetwork network_;
  common::LstmState state_;
  std::vector<float> q_;
  double epsilon_;
  std::mt19937_64 rng_;
};

}  // namespace lsnav::actors
