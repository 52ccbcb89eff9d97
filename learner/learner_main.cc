// lsnav-learner: trains the LSTM-DQN from actors' sequences and broadcasts weights.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "common/cli/command_line.h"
#include "common/logging/process_logger.h"

int main(int argc, char** argv) {
  CLI::App app("lsnav-learner: trains the LSTM-DQN from the actors' sequences and "
               "broadcasts weights over Fast DDS",
               "lsnav-learner");
  lsnav::common::ConfigFlags config_flags;
  config_flags.AddTo(&app);
  std::string log_level = "info";
  lsnav::common::AddLogLevelFlag(&app, &log_level);
  const int parse_code = lsnav::common::ParseCommandLine(&app, argc, argv);
  if (parse_code >= 0) return parse_code;

  lsnav::common::InitProcessLogger("lsnav-learner", log_level);
  lsnav::proto::ExperimentConfig config;
  std::string error;
  if (!config_flags.Load(&config, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  spdlog::info("config {} valid (experiment '{}')", config_flags.path(), config.experiment_id());
  return 0;
}
