#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav bench sim|scanmatch|env|learner`: benchmarks that print one JSON object with --json, a table otherwise.
void AddBenchCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
