#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav locdemo`: Fig. 6, det C and pose error from a room into a corridor.
void AddLocDemoCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
