#include "cli/checkpoint_policy.h"

#include <fmt/format.h>

#include "actors/actor/greedy_q_policy.h"
#include "learner/policy_file.h"

namespace lsnav::cli {

bool LoadCheckpointPolicy(const proto::ExperimentConfig& config, const std::string& path, double epsilon,
                          uint64_t seed, CheckpointPolicy* loaded, std::string* error) {
  learner::PolicyFile file;
  if (!learner::ReadPolicyFile(path, &file, error)) return false;
  const int observation = config.lidar().num_beams() + 2;
  const int actions = config.env().actions().angular_velocities_size();
  if (file.network.input_size() != observation || file.network.num_actions() != actions) {
    *error = fmt::format(
        "{}: its network takes {} inputs and chooses among {} actions, but this config's environment gives {} "
        "(lidar.num_beams + 2) and has {} (env.actions.angular_velocities)",
        path, file.network.input_size(), file.network.num_actions(), observation, actions);
    return false;
  }
  loaded->policy = std::make_unique<actors::GreedyQPolicy>(common::NetworkLayout(file.network), file.weights,
                                                           epsilon, seed);
  loaded->commit = file.commit;
  loaded->config_hash = file.config_hash;
  return true;
}

}  // namespace lsnav::cli
