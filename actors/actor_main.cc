// lsnav-actor: simulates robots and publishes sequences to the learner.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "common/cli/command_line.h"
#include "common/logging/process_logger.h"

int main(int argc, char** argv) {
  CLI::App app("lsnav-actor: steps environments with the current policy and publishes "
               "sequence transitions to the learner over Fast DDS",
               "lsnav-actor");
  lsnav::common::ConfigFlags config_flags;
  config_flags.AddTo(&app);
  std::string log_level = "info";
  lsnav::common::AddLogLevelFlag(&app, &log_level);
  const int parse_code = lsnav::common::ParseCommandLine(&app, argc, argv);
  if (parse_code >= 0) return parse_code;

  lsnav::common::InitProcessLogger("lsnav-actor", log_level);
  lsnav::proto::ExperimentConfig config;
  std::string error;
  if (!config_flags.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  spdlog::info("config {} valid (experiment '{}')", config_flags.path(), config.experiment_id());
  return 0;
}
