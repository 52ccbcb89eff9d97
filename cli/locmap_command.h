#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav locmap`: an SVG of a map with, per cell, how often the LOST detector fires and
// how often the true error really degrades.
void AddLocMapCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
