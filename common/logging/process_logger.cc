#include "common/logging/process_logger.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace lsnav::common {

const std::vector<std::string>& LogLevelNames() {
  static const std::vector<std::string> kNames = {"trace", "debug", "info",
                                                  "warn",  "error", "off"};
  return kNames;
}

void InitProcessLogger(const std::string& process_name, const std::string& level) {
  auto logger = spdlog::get(process_name);
  if (!logger) logger = spdlog::stderr_logger_mt(process_name);
  logger->set_pattern("%Y-%m-%d %H:%M:%S.%e %n %l: %v");
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
}

}  // namespace lsnav::common
