#pragma once

#include <cstddef>

#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::common {

// The ranges an honest actor's episode record keeps on this experiment, so that a record
// from a buggy or hostile peer (steps -1, NaN det, SPL -5, a 200 KB map name) is refused
// before it reaches episodes.jsonl or the success rate.
struct EpisodeLimits {
  int max_steps = 0;
  double max_abs_return = 0;   // max_steps x the largest |reward| of one decision
  double max_path_m = 0;       // the distance max_steps decisions can drive
  size_t max_name_chars = 0;   // map and scenario names
};

EpisodeLimits EpisodeLimitsOf(const proto::ExperimentConfig& config);

// nullptr if `r` fits, else the field at fault: "outcome", "steps", "episode_return",
// "path_length_m", "shortest_path_m", "spl", "max_log10_det", "mean_log10_det",
// "unsafe_steps", "final_position_error_m", "max_health_signal", "map", "scenario".
const char* EpisodeRejection(const proto::EpisodeRecord& r, const EpisodeLimits& limits);

}  // namespace lsnav::common
