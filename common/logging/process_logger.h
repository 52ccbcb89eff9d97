#pragma once

#include <string>
#include <vector>

namespace lsnav::common {

// Log levels accepted by every executable's --log-level flag.
const std::vector<std::string>& LogLevelNames();

// Creates this process's one named logger (to stderr) and makes it spdlog's default,
// so library code logs through spdlog::info() etc. without knowing the process.
void InitProcessLogger(const std::string& process_name, const std::string& level);

}  // namespace lsnav::common
