#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::cli::launch {

// Runs an lsnav-learner and two lsnav-actor processes in a scratch directory on a DDS
// partition of this launch's own, kills actor 1 and starts it again `restarts` times,
// and times each restart from its spawn to acting with its first weights.
bool RunRestartBenchmark(const proto::ExperimentConfig& config, int restarts, proto::RestartBenchmark* result,
                         std::string* error);

}  // namespace lsnav::cli::launch
