#pragma once

#include <string>

namespace lsnav::common {

// Resolves a path to a shipped data file (configs, maps). A path that exists as given
// wins; otherwise a relative path is looked up under $LSNAV_DATA_DIR and then under the
// source tree lsnav was built from, so the binaries work from any directory.
std::string ResolveDataPath(const std::string& path);

}  // namespace lsnav::common
