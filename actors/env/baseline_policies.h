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

// A random walk that keeps off the walls: holds a random action among those with room
// for a random 1-15 steps; with no room anywhere, turns toward the most. It goes where
// no start-goal pair leads, hugging walls and turning, as an untrained agent does.
class WanderPolicy : public Policy {
 public:
  WanderPolicy(std::vector<double> angular_velocities, uint64_t seed);
  int Act(const std::vector<float>& observation) override;

 private:
  std::vector<double> angular_velocities_;
  std::mt19937_64 rng_;
  int action_ = 0;
  int hold_ = 0;
};

// "goal_seeker", "wander" or "random"; nullptr and `error` for another name.
std::unique_ptr<Policy> MakeBaselinePolicy(const std::string& name, const std::vector<double>& angular_velocities,
                                           uint64_t seed, std::string* error);

}  // namespace lsnav::actors::env
