#pragma once

#include <memory>
#include <string>

#include "actors/env/policy.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::cli {

// A trained agent from a checkpoint (lsnav train's checkpoint.pt), acting greedily with
// the actors' Eigen network. `config` must describe the same network (the run's
// config.textproto does); nullptr and `error` otherwise or if the file is unreadable.
std::unique_ptr<actors::env::Policy> LoadCheckpointPolicy(const proto::ExperimentConfig& config,
                                                          const std::string& path, std::string* error);

}  // namespace lsnav::cli
