#pragma once

#include <string>

#include "actors/env/health_drive.h"
#include "lsnav/proto/map.pb.h"

namespace lsnav::actors::env {

// Where localisation fails on a map, as the user sees it: two copies of the map side by
// side, cut into `cell_m` cells. Left, the fraction of scans in each cell that the LOST
// detector flags at `threshold` (what the agent will learn to avoid); right, the fraction
// of labelled scans the drift label calls degrading (what really happens). The drawn
// UNSAFE regions are shaded in both, as a cross-check.
std::string RenderHealthMap(const proto::Map& map, const HealthDataset& dataset, double threshold, double cell_m,
                            const std::string& signal_name);

}  // namespace lsnav::actors::env
