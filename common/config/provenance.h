#pragma once

#include <string>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

// Where a result came from, recorded in summary.json, checkpoints and evaluations.

// The commit lsnav was built from ("<40 hex>[-dirty]", or "unknown" outside a git checkout).
std::string BuildCommit();

// 16 hex digits: FNV-1a (64 bit) of the effective config's protobuf text format, which
// prints fields in number order, so equal configs hash equally however they were written
// (file, overrides, defaults). experiment_id is left out: it names a launch (lsnav train
// makes it unique per launch for its DDS partition), not what was run.
std::string ConfigHash(const proto::ExperimentConfig& config);

// 16 hex digits: FNV-1a (64 bit) of `text`.
std::string TextHash(const std::string& text);

}  // namespace lsnav::common
