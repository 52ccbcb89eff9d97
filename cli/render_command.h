#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav render --map M --out F.svg [--trajectories FILE]`.
void AddRenderCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
