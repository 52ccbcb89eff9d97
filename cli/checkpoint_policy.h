#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "actors/env/policy.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::cli {

struct CheckpointPolicy {
  std::unique_ptr<actors::env::Policy> policy;
  std::string commit, config_hash;  // the file's provenance
};

// A trained agent from a checkpoint.pt or model.pt, acting with the actors' Eigen network
// in the layout the file names (greedy, or epsilon-greedy with `seed`). Fails with one
// line if the file is unreadable or if its network does not fit the environment of
// `config` (the observation size, the number of actions).
bool LoadCheckpointPolicy(const proto::ExperimentConfig& config, const std::string& path, double epsilon,
                          uint64_t seed, CheckpointPolicy* loaded, std::string* error);

}  // namespace lsnav::cli
