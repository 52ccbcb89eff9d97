#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav calibrate`: suggests det_threshold from det C inside and outside unsafe regions.
void AddCalibrateCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
