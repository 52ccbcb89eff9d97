#pragma once

#include <CLI/CLI.hpp>

namespace lsnav::cli {

// `lsnav train`: the main job. For now only --inprocess (environments and learner in
// this process); the distributed form over Fast DDS comes with lsnav-actor/-learner.
void AddTrainCommand(CLI::App* app, int* exit_code);

}  // namespace lsnav::cli
