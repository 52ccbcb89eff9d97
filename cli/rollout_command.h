#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav rollout`: runs a baseline policy and reports outcome rates, SPL and unsafe entries.
void AddRolloutCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
