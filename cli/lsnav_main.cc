// lsnav: the user's front door. Each subcommand lives in its own file.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "cli/bench_command.h"
#include "cli/calibrate_command.h"
#include "cli/config_command.h"
#include "cli/curves_command.h"
#include "cli/eval_command.h"
#include "cli/locdemo_command.h"
#include "cli/locmap_command.h"
#include "cli/render_command.h"
#include "cli/results_command.h"
#include "cli/rollout_command.h"
#include "cli/train_command.h"
#include "common/cli/command_line.h"
#include "common/logging/process_logger.h"
#include "learner/allocator_tuning.h"

int main(int argc, char** argv) {
  lsnav::learner::KeepFreedTensorMemoryInTheHeap();  // `train --inprocess` and the benchmarks train here
  CLI::App app("lsnav: localisation-safe mapless navigation, trained over Fast DDS", "lsnav");
  // Not require_subcommand(): CLI11 would then report a missing subcommand before an
  // unknown flag, hiding the real mistake.
  app.require_subcommand(0, 1);
  std::string log_level = "info";
  lsnav::common::AddLogLevelFlag(&app, &log_level);
  app.parse_complete_callback(
      [&log_level] { lsnav::common::InitProcessLogger("lsnav", log_level); });

  int exit_code = 0;
  lsnav::cli::AddTrainCommand(&app, &exit_code);
  lsnav::cli::AddConfigCommand(&app, &exit_code);
  lsnav::cli::AddRenderCommand(&app, &exit_code);
  lsnav::cli::AddCurvesCommand(&app, &exit_code);
  lsnav::cli::AddRolloutCommand(&app, &exit_code);
  lsnav::cli::AddEvalCommand(&app, &exit_code);
  lsnav::cli::AddResultsCommand(&app, &exit_code);
  lsnav::cli::AddLocDemoCommand(&app, &exit_code);
  lsnav::cli::AddCalibrateCommand(&app, &exit_code);
  lsnav::cli::AddLocMapCommand(&app, &exit_code);
  lsnav::cli::AddBenchCommand(&app, &exit_code);

  const int parse_code = lsnav::common::ParseCommandLine(&app, argc, argv);
  if (parse_code >= 0) return parse_code;
  if (app.get_subcommands().empty()) {
    std::fprintf(stderr, "lsnav: a command is required (see --help)\n");
    return 2;
  }
  return exit_code;
}
