#pragma once

#include <chrono>

#include "common/rl/policy_weights.h"

namespace lsnav::actors {

// Where an actor's weights come from: a mailbox filled by the training thread
// (in-process) or the weights channel (Fast DDS). Called from the actor's thread.
class WeightsSource {
 public:
  virtual ~WeightsSource() = default;
  // Moves out the newest weights if any arrived since the last call.
  virtual bool TakeNewer(common::PolicyWeights* weights) = 0;
  // Waits up to `timeout` for weights not yet taken; true if there are some.
  virtual bool WaitForNewer(std::chrono::milliseconds timeout) = 0;
};

}  // namespace lsnav::actors
