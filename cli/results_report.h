#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli {

// docs/results.md's tables from scripts/reproduce.sh's result files, in Markdown:
// - training: per experiment, its seeds, episodes, wall-clock and final training window;
// - one table per evaluation (train, corridor, unseen_1, ...): per experiment the mean
//   over its seeds of each rate, followed by every seed's value;
// - the comparisons the results discuss, with pooled episodes and a 95% interval of the
//   difference (Newcombe): corridor success full - mlp, and localisation failures on
//   train ground_truth - full.
// Experiments appear as full, no_rlost, mlp, ground_truth, then any others by name.
std::string ResultTables(const std::vector<proto::ExperimentResult>& results);

}  // namespace lsnav::cli
