#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// Checks every rule of an experiment config: signs, ranges, sizes that must agree
// across components and non-empty sets. Returns one line per violation, each naming
// the field path and the rule ("env.reward.r_lost: must be < 0, got 5"); empty if valid.
std::vector<std::string> ValidateExperimentConfig(const proto::ExperimentConfig& config);

}  // namespace lsnav::common
