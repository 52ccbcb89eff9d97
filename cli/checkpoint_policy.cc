#include "cli/checkpoint_policy.h"

#include "actors/actor/greedy_q_policy.h"
#include "learner/trainer.h"

namespace lsnav::cli {

std::unique_ptr<actors::env::Policy> LoadCheckpointPolicy(const proto::ExperimentConfig& config,
                                                          const std::string& path, std::string* error) {
  learner::Trainer trainer(config, config.seed());
  if (!trainer.Load(path, error)) return nullptr;
  return std::make_unique<actors::GreedyQPolicy>(trainer.layout(), trainer.OnlineWeights());
}

}  // namespace lsnav::cli
