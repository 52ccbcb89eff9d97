#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav curves RUN_DIR...`: the runs' learning curves overlaid in one SVG.
void AddCurvesCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
