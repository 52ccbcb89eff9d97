#include "common/config/data_path.h"

#include <cstdlib>
#include <filesystem>

namespace lsnav::common {

std::string ResolveDataPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::exists(path) || fs::path(path).is_absolute()) return path;
  const char* env_root = std::getenv("LSNAV_DATA_DIR");
  for (const char* root : {env_root, LSNAV_SOURCE_DIR}) {
    if (root == nullptr || *root == '\0') continue;
    const fs::path candidate = fs::path(root) / path;
    if (fs::exists(candidate)) return candidate.string();
  }
  return path;
}

}  // namespace lsnav::common
