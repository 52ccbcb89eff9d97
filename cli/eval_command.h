#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav eval --checkpoint C --map M [--scenario S|all] --episodes N --pose P --seed K
// [--epsilon E] [--json] [--svg F]`: a trained agent's outcome rates with 95% intervals.
void AddEvalCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
