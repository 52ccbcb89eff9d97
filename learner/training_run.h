#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/rl/sequence.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::learner {

struct TrainingBudget {
  double minutes = 5;
  int64_t max_updates = 0;          // 0: no limit
  double target_success_rate = 0;   // stop once the last-100 success rate reaches it; 0: off

  // How much of what ends the run first is used, in [0, 1]: its minutes (this
  // session's `seconds`) or its updates (the run's, as RunUntil counts them).
  double Spent(double seconds, int64_t updates) const {
    double spent = seconds / (minutes * 60);
    if (max_updates > 0) spent = std::max(spent, static_cast<double>(updates) / max_updates);
    return std::clamp(spent, 0.0, 1.0);
  }
};

// The learner's half of a training run, the same for `lsnav train --inprocess` and for
// lsnav-learner, so that the two differ only in how sequences arrive. It owns the
// replay, the trainer on a thread of its own, and (through a RunRecorder) the run
// directory:
//   config.textproto  the config as run
//   episodes.jsonl    every finished episode's record, stamped with wall_seconds
//   progress.csv      one line per progress period
//   checkpoint.pt     every checkpoint_period_s and at the end, atomically
//   curve.svg, summary.json   at the end
// The replay is not checkpointed: a resumed run refills it from the actors (as R2D2).
class TrainingRun {
 public:
  // Called on the training thread with every broadcast of the online weights.
  using WeightsSink = std::function<void(uint64_t version, const std::vector<float>& weights)>;

  // Creates `out_dir` and writes the config. With `resume`, loads out_dir/checkpoint.pt and
  // carries on its records (episode window, wall clock). nullptr and a one-line `error`
  // if the directory or the checkpoint will not do.
  static std::unique_ptr<TrainingRun> Open(const proto::ExperimentConfig& config, const std::string& out_dir,
                                           bool resume, WeightsSink weights, std::string* error);
  ~TrainingRun();

  // Broadcasts the current weights, then trains on its own thread until Stop().
  void Start();
  // Waits while the rate limiter says the learner is behind; false on timeout or after Stop().
  bool Insert(const common::Sequence& sequence, std::chrono::milliseconds timeout);
  // Waits up to `timeout` until an Insert would not wait; false on timeout or after Stop().
  bool WaitForInsertRoom(std::chrono::milliseconds timeout);
  // Records a finished episode. Thread-safe.
  void AddEpisode(const proto::EpisodeRecord& record);
  // Logs a progress line (with `extra()` appended) and a progress.csv row every 5 s until
  // the budget is spent or `stop` is set.
  void RunUntil(const TrainingBudget& budget, const std::atomic<bool>& stop, const std::function<std::string()>& extra);
  // Ends training: no more updates, Insert() fails at once. Idempotent.
  void Stop();
  // Stops, then writes the final checkpoint, curve.svg and summary.json (RunRecorder),
  // and returns the summary for the caller to add counts only it knows to.
  bool Finish(proto::TrainingSummary* summary, std::string* error);
  // Rewrites summary.json with those additions.
  bool WriteSummary(const proto::TrainingSummary& summary, std::string* error) const;

  bool stopped() const;
  int64_t updates() const;
  uint64_t weights_version() const;
  int64_t skipped_updates() const;
  int64_t weights_withheld() const;
  int64_t episodes() const;
  double success_rate() const;
  double seconds() const;
  const std::string& out_dir() const;

 private:
  struct State;
  explicit TrainingRun(std::unique_ptr<State> state);
  void Train();
  // Hands the online weights to the sink unless they are not finite (then counted).
  bool Broadcast();
  std::unique_ptr<State> s_;
};

}  // namespace lsnav::learner
