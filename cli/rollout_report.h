#pragma once

#include <string>
#include <vector>

#include "actors/env/nav_map.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli {

// What `lsnav rollout` and `lsnav eval` print without --json: the heading, the outcome
// rates with their 95% intervals, SPL, steps, path length and unsafe entries, then one
// line per scenario if there are scenario rows.
void PrintRolloutSummary(const std::string& heading, const proto::RolloutSummary& summary);

// The episodes' true and estimated trajectories drawn on the map.
bool WriteTrajectorySvg(const std::string& path, const proto::ExperimentConfig& config,
                        const actors::env::NavMap& map, const std::vector<proto::Trajectory>& trajectories,
                        std::string* error);

}  // namespace lsnav::cli
