#pragma once

#include <string>

#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/localisation.pb.h"

namespace lsnav::actors::slam {

// Times the localiser per raw scan over shortest-path drives on the configured map:
// match (rotation search + Gauss-Newton), map update, covariance. Medians, mean and
// worst, all measured in one run.
bool RunScanMatchBenchmark(const proto::ExperimentConfig& config, int scans,
                           proto::ScanMatchBenchmark* result, std::string* error);

}  // namespace lsnav::actors::slam
