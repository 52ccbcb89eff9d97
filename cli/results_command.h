#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav results RESULT.json... [--markdown F]`: scripts/reproduce.sh's result files as tables.
void AddResultsCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
