#pragma once

#include <string>

namespace lsnav::common {

// Writes `content` to `path` through a temporary file and a rename, so a failed write
// never leaves a truncated file behind. On failure returns false with a one-line error.
bool WriteFileAtomically(const std::string& path, const std::string& content, std::string* error);

}  // namespace lsnav::common
