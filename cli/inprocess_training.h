#pragma once

#include <atomic>
#include <string>

#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli {

struct TrainingBudget {
  double minutes = 5;
  int64_t max_updates = 0;          // 0: no limit
  double target_success_rate = 0;   // stop once the last-100 success rate reaches it; 0: off
};

// `lsnav train --inprocess`: environments stepped in this process feed the replay
// directly (no DDS). One thread steps the environments with the Eigen policy, one trains;
// they meet at the replay's rate limiter and a weights mailbox. Writes to `out_dir`:
// config.textproto, episodes.jsonl (every episode's record), trajectories.jsonl (every
// 10th episode), progress.csv, checkpoint.pt and summary.json. Stops on the budget or
// when `stop` becomes true (SIGINT/SIGTERM).
bool RunInProcessTraining(const proto::ExperimentConfig& config, const TrainingBudget& budget,
                          const std::string& out_dir, const std::atomic<bool>& stop,
                          proto::TrainingSummary* summary, std::string* error);

}  // namespace lsnav::cli
