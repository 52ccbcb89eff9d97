#pragma once

#include <vector>

#include "actors/env/policy.h"
#include "common/nn/eigen_q_network.h"

namespace lsnav::actors {

// A trained agent's own driving: the Eigen LSTM-DQN from flat weights, acting greedily
// (the highest Q-value), its recurrent state carried across an episode's steps.
class GreedyQPolicy : public env::Policy {
 public:
  GreedyQPolicy(const common::NetworkLayout& layout, const std::vector<float>& weights);
  void Reset() override;
  int Act(const std::vector<float>& observation) override;

 private:
  common::EigenQNetwork network_;
  common::LstmState state_;
  std::vector<float> q_;
};

}  // namespace lsnav::actors
