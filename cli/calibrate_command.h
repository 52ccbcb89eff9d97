#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav calibrate`: the candidate LOST signals against the drift label on ground-truth
// drives, with the configured detector at its threshold and a suggested one.
void AddCalibrateCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
