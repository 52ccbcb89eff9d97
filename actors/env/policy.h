#pragma once

#include <vector>

namespace lsnav::actors::env {

// Chooses an action index from the agent's observation. A policy may keep state across
// the steps of an episode (an LSTM does); Reset() starts a new one.
class Policy {
 public:
  virtual ~Policy() = default;
  virtual void Reset() {}
  virtual int Act(const std::vector<float>& observation) = 0;
};

}  // namespace lsnav::actors::env
