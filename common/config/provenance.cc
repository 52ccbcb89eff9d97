#include "common/config/provenance.h"

#include <fmt/format.h>
#include <google/protobuf/text_format.h>

#include <cstdint>

#include "build_commit.h"

namespace lsnav::common {

std::string BuildCommit() { return LSNAV_BUILD_COMMIT; }

std::string ConfigHash(const proto::ExperimentConfig& config) {
  proto::ExperimentConfig what = config;
  what.clear_experiment_id();
  std::string text;
  google::protobuf::TextFormat::PrintToString(what, &text);
  return TextHash(text);
}

std::string TextHash(const std::string& text) {
  uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", hash);
}

}  // namespace lsnav::common
