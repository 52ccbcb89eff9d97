#pragma once

#include <string>
#include <vector>

#include "lsnav/proto/config.pb.h"

namespace lsnav::common {

inline constexpr char kDefaultConfigPath[] = "configs/paper.textproto";

// Reads an experiment config from a text-format file, applies "field.path=value"
// overrides in order, then validates the result. On failure returns false and sets
// `error` to one line per problem (file position, override or field rule).
bool LoadExperimentConfig(const std::string& path, const std::vector<std::string>& overrides,
                          proto::ExperimentConfig* config, std::string* error);

}  // namespace lsnav::common
