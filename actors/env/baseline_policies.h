#pragma once

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "actors/env/policy.h"

namespace lsnav::actors::env {

// The paper's "shortest path strategy" reference (Fig. 9): steers toward the goal's
// bearing as the observation reports it (so from the estimated pose), avoiding
// directions without room. Reads only the observation, like an agent.
class GoalSeekerPolicy : public Policy {
 public:
  /// rad/s, one per action
  explicit GoalSeekerPolicy(std::vector<double> angular_velocities);
  int Act(const std::vector<float>& observation) override;

 private:
  std::vector<double> angular_velocities_;
};

// Uniformly random actions.
class RandomPolicy : public Policy {
 public:
  RandomPolicy(int num_actions, uint64_t seed);
  int Act(const std::vector<float>& observation) override;

 private:
  std::mt19937_64 rng_;
  std::uniform_int_distribution<int> pick_;
};

// "goal_seeker" or "random"; nullptr and `error` for another name.
std::unique_ptr<Policy> MakeBaselinePolicy(const std::string& name, const std::vector<double>& angular_velocities,
                                           uint64_t seed, std::string* error);

}  // namespace lsnav::actors::env
