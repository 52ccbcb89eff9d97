#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

// Times learner updates on synthetic sequences of the configured shape: full updates
// (replay sample, update, priority write-back) and bare updates on a prebuilt batch,
// interleaved in one run; and one-step batch-1 inference with Eigen and with libtorch.
proto::LearnerBenchmark RunLearnerBenchmark(const proto::ExperimentConfig& config, int updates);

}  // namespace lsnav::learner
