#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::env {

// Times full environment steps (physics, raw scans, scan matching, map updates, reward)
// on the configured map with the goal-seeker policy, resets included in the wall time.
bool RunEnvBenchmark(const proto::ExperimentConfig& config, int steps, proto::EnvBenchmark* result,
                     std::string* error);

}  // namespace lsnav::actors::env
