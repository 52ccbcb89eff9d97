#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "learner/training_run.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {

// One lsnav-learner process: a TrainingRun fed over Fast DDS. An ingest thread takes
// the actors' sequences into the replay (its waits are the actors' backpressure), the
// listener thread records their episodes, and the training thread broadcasts weights.
// Writes status.json (a LearnerStatus) into the run directory every second.
class DistributedLearner {
 public:
  static std::unique_ptr<DistributedLearner> Create(const proto::ExperimentConfig& config, const std::string& out_dir,
                                                    bool resume, std::string* error);
  ~DistributedLearner();
  // Trains until the budget is spent or `signals` rises; then drains: training stops, a
  // final checkpoint is written, and sequences are still taken (and counted) until
  // `signals` rises again or `drain_timeout_s` passes. Then writes summary.json.
  // `on_state` (may be empty) hears each change of state (DRAINING, DONE) as it happens.
  using StateSink = std::function<void(proto::LearnerStatus::State)>;
  bool Run(const TrainingBudget& budget, const std::atomic<int>& signals, double drain_timeout_s,
           const StateSink& on_state, proto::TrainingSummary* summary, std::string* error);

 private:
  struct Impl;
  explicit DistributedLearner(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::learner
