#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav config check|print`: validates a config or prints the effective one.
void AddConfigCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
