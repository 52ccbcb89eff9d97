#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::env {

// Times loading the configured map (parse, checks, the start sampler's grid, the path and
// shaping grids) and, side by side in each round, the start sampler's clearance grid
// against the per-cell rule it must equal (every cell against every wall).
bool RunMapBenchmark(const proto::ExperimentConfig& config, int loads, proto::MapBenchmark* result,
                     std::string* error);

}  // namespace lsnav::actors::env
