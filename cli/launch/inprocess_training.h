#pragma once

#include <atomic>
#include <string>

#include "learner/training_run.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli::launch {

// `lsnav train --inprocess`: environments stepped in this process feed the learner's
// TrainingRun directly (no DDS). One thread steps the environments with the Eigen policy,
// the run's thread trains; they meet at the replay's rate limiter and a weights mailbox.
// Writes the run directory (see TrainingRun) plus trajectories.jsonl (every 10th
// episode). Stops on the budget or when `stop` becomes true (SIGINT/SIGTERM).
bool RunInProcessTraining(const proto::ExperimentConfig& config, const learner::TrainingBudget& budget,
                          const std::string& out_dir, const std::atomic<bool>& stop,
                          proto::TrainingSummary* summary, std::string* error);

}  // namespace lsnav::cli::launch
