#pragma once

#include <string>

#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::actors::sim {

// Times the simulator on the configured map: a robot driving random actions from random
// starts, each control period timed as physics, our raw scan, and the same scan through
// b2World::RayCast, side by side in one run. Reports medians. Returns false with
// `error` if the map does not load.
bool RunSimBenchmark(const proto::ExperimentConfig& config, int iterations,
                     proto::SimBenchmark* result, std::string* error);

}  // namespace lsnav::actors::sim
