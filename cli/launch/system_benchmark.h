#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::cli::launch {

// Runs `lsnav train --inprocess`, then the learner with 1, 2 and 4 actor processes, each
// for `seconds`, one after another on this machine, in scratch run directories; `repeats`
// times over, reporting medians. With `security_keys` (deploy/security/make-keys.sh's
// directory), every round also runs the 2-actor case with DDS Security on.
bool RunSystemBenchmark(const proto::ExperimentConfig& config, int seconds, int repeats,
                        const std::string& security_keys, proto::SystemBenchmark* result, std::string* error);

}  // namespace lsnav::cli::launch
