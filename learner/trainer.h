#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/nn/network_layout.h"
#include "learner/learning_rate_schedule.h"
#include "learner/replay/recurrent_replay.h"
#include "lsnav/proto/config.pb.h"

namespace lsnav::learner {

struct UpdateStats {
  // false: the loss or the gradient was not finite, and the update was skipped.
  bool applied = true;
  double loss = 0;
  double mean_q = 0;
  double mean_abs_td = 0;
};

// The LSTM-DQN learner: double DQN with a target network copied every
// target_update_period updates, n-step targets, R2D2 burn-in (the first burn_in steps
// of each sequence only warm up both networks' states, without gradient), Huber loss
// weighted by importance weights, Adam and gradient-norm clipping, optional value
// rescaling. libtorch stays behind this header. Not thread-safe: one training thread.
class Trainer {
 public:
  Trainer(const proto::ExperimentConfig& config, uint64_t seed);
  ~Trainer();

  // One update on a sampled batch; fills one new priority per sequence,
  // eta * max|delta| + (1 - eta) * mean|delta| over its trained steps. A batch whose loss
  // or gradient is not finite changes nothing (no step, no priorities, no update count)
  // and is counted in skipped_updates(): one bad batch must not turn every weight NaN.
  UpdateStats Update(const std::vector<SampledSequence>& batch, std::vector<double>* priorities);

  // The targets and the trained-step mask (time-major [t * batch + b]) that Update would
  // use for this batch, computed by the same code, without updating anything.
  struct Targets {
    std::vector<float> values;
    std::vector<float> trained;  // 1 for a step the loss counts, 0 for burn-in and padding
  };
  Targets TargetsFor(const std::vector<SampledSequence>& batch) const;

  std::vector<float> OnlineWeights() const;
  // Replaces both networks' weights (flat, in layout() order): an initial model, or a
  // test that must know the networks' Q-values.
  void SetWeights(const std::vector<float>& online, const std::vector<float>& target);
  const common::NetworkLayout& layout() const { return layout_; }
  int64_t updates() const { return updates_; }
  int64_t skipped_updates() const { return skipped_updates_; }
  // The step size the next update takes (LearningRateSchedule at updates() and the
  // budget spent).
  double learning_rate() const;
  // The share of the run's budget spent, in [0, 1], which a budget-relative decay reads;
  // it applies from the next update on.
  void SetBudgetSpent(double share);

  // Checkpoints hold the model, the target, the optimiser, the update count and the
  // config, written atomically (temporary file, fsync, rename). Load fails with one
  // line naming the file and the problem (unreadable, corrupt, another layout).
  bool Save(const std::string& path, std::string* error) const;
  bool Load(const std::string& path, std::string* error);
  // model.pt: the online network, its layout and the config only, about a fifth of a
  // checkpoint; what `lsnav eval` needs and models/ ships (policy_file.h reads both).
  // Both carry the commit and the config hash.
  bool SaveModel(const std::string& path, std::string* error) const;

  // Q-values of the online network for observations [T, 1, input] from a zero state.
  std::vector<float> QValues(const std::vector<float>& observations, int steps) const;

 private:
  struct Model;
  struct ForwardPass;
  // The online Q-values (with their gradient), the targets and the mask for a batch.
  ForwardPass Forward(const std::vector<SampledSequence>& samples) const;
  bool Write(const std::string& path, bool with_training_state, std::string* error) const;
  void ApplyLearningRate();
  const proto::ExperimentConfig config_;
  const common::NetworkLayout layout_;
  const LearningRateSchedule schedule_;
  std::unique_ptr<Model> model_;
  int64_t updates_ = 0;
  double budget_spent_ = 0;
  int64_t skipped_updates_ = 0;
};

}  // namespace lsnav::learner
