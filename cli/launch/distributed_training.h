#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "learner/training_run.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::cli::launch {

struct DistributedTrainingOptions {
  int actors = 2;
  learner::TrainingBudget budget;
  std::string out_dir;
  bool learner_log_to_file = false;  // else its progress lines go to this process's stderr
  // A directory of deploy/security/make-keys.sh's keys: DDS Security on, the learner and
  // the actors with their own role's credentials. Empty: the config's transport.security.
  std::string security_keys;
};

struct DistributedTrainingResult {
  proto::TrainingSummary summary;
  std::vector<proto::ActorStatus> actors;
  double train_seconds = 0;  // from launch until the learner stopped training
  double learner_cpu_seconds = 0;
  std::vector<double> actor_cpu_seconds;
};

// Creates `dir` and writes into it, as config.textproto for the children to read,
// `base` on a DDS partition of this launch's own (the experiment id gets this host's
// name and this process's id). Returns that file's path and sets `*launched` to what it
// wrote, or returns "" with `error` set.
std::string WriteLaunchConfig(const proto::ExperimentConfig& base, const std::string& dir,
                              proto::ExperimentConfig* launched, std::string* error);

// `lsnav train`: one lsnav-learner and `actors` lsnav-actor child processes on this host,
// talking over Fast DDS on a partition of their own (the experiment id gets this
// launch's host and pid). When the learner's budget is spent (or on SIGINT/SIGTERM,
// which are forwarded), the actors are stopped first, so the learner counts their last
// sequences, then the learner. Reports every child's exit. The run directory gets the
// learner's files (see TrainingRun), actor_<i>.json and .log, and a summary.json that
// adds the actors' side (sequences_sent, actor_weights_versions, env steps).
bool RunDistributedTraining(const proto::ExperimentConfig& config, const DistributedTrainingOptions& options,
                            const std::atomic<bool>& stop, DistributedTrainingResult* result, std::string* error);

}  // namespace lsnav::cli::launch
