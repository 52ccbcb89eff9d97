#include "learner/trainer.h"

#include <google/protobuf/text_format.h>
#include <torch/torch.h>

#include <cmath>
#include <cstdio>

#include "common/config/provenance.h"
#include "common/io/output_file.h"
#include "learner/n_step.h"
#include "learner/q_network.h"
#include "learner/torch_error.h"

namespace lsnav::learner {
namespace {

// Sequences -> time-major tensors.
struct Batch {
  torch::Tensor observations;  // [L + 1, B, input]
  torch::Tensor actions;       // [L, B] int64
  torch::Tensor h0, c0;        // [1, B, H]
  std::vector<float> rewards, discounts, valid;  // [L * B], time-major
  std::vector<float> weights;                    // [B]
  std::vector<bool> starts_episode;              // [B]
  torch::Tensor starts;                          // [B] float, 1 where the sequence starts its episode
};

Batch ToBatch(const std::vector<SampledSequence>& samples, int hidden) {
  const int batch = static_cast<int>(samples.size());
  const int length = samples[0].sequence.length;
  const int input = samples[0].sequence.observation_size;
  Batch out;
  out.observations = torch::empty({length + 1, batch, input});
  out.actions = torch::empty({length, batch}, torch::kInt64);
  out.h0 = torch::zeros({1, batch, hidden});
  out.c0 = torch::zeros({1, batch, hidden});
  out.rewards.resize(static_cast<size_t>(length) * batch);
  out.discounts.resize(out.rewards.size());
  out.valid.resize(out.rewards.size());
  auto obs = out.observations.accessor<float, 3>();
  auto act = out.actions.accessor<int64_t, 2>();
  for (int b = 0; b < batch; ++b) {
    const common::Sequence& s = samples[b].sequence;
    for (int t = 0; t <= length; ++t) {
      for (int i = 0; i < input; ++i) obs[t][b][i] = s.observation(t)[i];
    }
    for (int t = 0; t < length; ++t) {
      act[t][b] = s.actions[t];
      out.rewards[t * batch + b] = s.rewards[t];
      out.discounts[t * batch + b] = s.discounts[t];
      out.valid[t * batch + b] = s.valid[t];
    }
    if (hidden > 0 && static_cast<int>(s.initial_h.size()) == hidden) {
      out.h0[0][b].copy_(torch::from_blob(const_cast<float*>(s.initial_h.data()), {hidden}));
      out.c0[0][b].copy_(torch::from_blob(const_cast<float*>(s.initial_c.data()), {hidden}));
    }
    out.weights.push_back(static_cast<float>(samples[b].weight));
    out.starts_episode.push_back(s.starts_episode);
  }
  out.starts = torch::empty({batch});
  for (int b = 0; b < batch; ++b) out.starts[b] = out.starts_episode[b] ? 1.0f : 0.0f;
  return out;
}

}  // namespace

struct Trainer::Model {
  Model(const proto::NetworkOptions& network, const proto::LearnerOptions& learner)
      : online(network),
        target(network),
        optimizer(online->parameters(),
                  torch::optim::AdamOptions(learner.learning_rate()).eps(learner.adam_epsilon())) {}
  QNetwork online;
  QNetwork target;
  torch::optim::Adam optimizer;
};

Trainer::Trainer(const proto::ExperimentConfig& config, uint64_t seed)
    : config_(config), layout_(config.network()), schedule_(config.learner()) {
  torch::manual_seed(seed);
  torch::set_num_threads(config.learner().torch_threads());
  model_ = std::make_unique<Model>(config.network(), config.learner());
  model_->target->FromFlat(layout_, model_->online->ToFlat(layout_));
  ApplyLearningRate();
}

Trainer::~Trainer() = default;

void Trainer::ApplyLearningRate() {
  const double rate = schedule_.At(updates_, budget_spent_);
  for (auto& group : model_->optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate);
}

void Trainer::SetBudgetSpent(double share) {
  if (share == budget_spent_) return;  // called before every update; it moves every 100 ms
  budget_spent_ = share;
  ApplyLearningRate();
}

double Trainer::learning_rate() const {
  return static_cast<const torch::optim::AdamOptions&>(model_->optimizer.param_groups().front().options()).lr();
}

struct Trainer::ForwardPass {
  torch::Tensor q;  // [steps + 1, B, A], online, with gradient
  std::vector<float> targets, trained;  // [steps * B]
  Batch batch;
  int steps = 0;
};

Trainer::ForwardPass Trainer::Forward(const std::vector<SampledSequence>& samples) const {
  const auto& learner = config_.learner();
  const auto& replay = config_.replay();
  const int hidden = config_.network().recurrent() ? config_.network().lstm_hidden_size() : 0;
  ForwardPass pass;
  pass.batch = ToBatch(samples, hidden);
  const Batch& batch = pass.batch;
  const int b = static_cast<int>(samples.size());
  const int steps = pass.steps = samples[0].sequence.length;
  const int burn_in = std::min(replay.burn_in(), steps);
  const int actions = config_.network().num_actions();

  // The online network over all steps. Burn-in warms the state without a gradient, as
  // in R2D2, except for the sequences that start their episode (TrainedSteps), which are
  // run through their first steps again with it: only those few pay for the backward
  // pass through the burn-in (a batch-wide one cost a fifth of the updates per second).
  const QNetworkImpl::State initial(batch.h0, batch.c0);
  torch::Tensor& q = pass.q;
  if (burn_in > 0) {
    const torch::Tensor warm = batch.observations.slice(0, 0, burn_in);
    QNetworkImpl::State state;
    {
      torch::NoGradGuard no_grad;
      state = std::get<1>(model_->online->forward(warm, initial));
    }
    torch::Tensor q_warm = torch::zeros({burn_in, b, actions});  // masked out where not recomputed
    const torch::Tensor starting = torch::nonzero(batch.starts).flatten();
    if (starting.numel() > 0) {
      const QNetworkImpl::State own(std::get<0>(initial).index_select(1, starting),
                                    std::get<1>(initial).index_select(1, starting));
      const auto [q_own, state_own] = model_->online->forward(warm.index_select(1, starting), own);
      q_warm = q_warm.index_copy(1, starting, q_own);
      state = QNetworkImpl::State(std::get<0>(state).index_copy(1, starting, std::get<0>(state_own)),
                                  std::get<1>(state).index_copy(1, starting, std::get<1>(state_own)));
    }
    q = torch::cat({q_warm, std::get<0>(model_->online->forward(batch.observations.slice(0, burn_in), state))}, 0);
  } else {
    q = std::get<0>(model_->online->forward(batch.observations, initial));
  }
  std::vector<float> bootstrap;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor q_target = std::get<0>(model_->target->forward(batch.observations, initial)).contiguous();
    const torch::Tensor q_online = q.detach().contiguous();
    bootstrap = BootstrapValues(q_online.data_ptr<float>(), q_target.data_ptr<float>(), steps + 1, b, actions,
                                learner.double_dqn());
    if (learner.value_rescaling()) {
      for (float& v : bootstrap) v = UnrescaleValue(v, learner.value_rescaling_epsilon());
    }
  }
  pass.targets = NStepTargets(batch.rewards, batch.discounts, batch.valid, bootstrap, steps, b, replay.n_step(),
                              learner.gamma());
  if (learner.value_rescaling()) {
    for (float& t : pass.targets) t = RescaleValue(t, learner.value_rescaling_epsilon());
  }
  pass.trained = TrainedSteps(batch.valid, batch.starts_episode, steps, b, burn_in);
  return pass;
}

Trainer::Targets Trainer::TargetsFor(const std::vector<SampledSequence>& batch) const {
  torch::NoGradGuard no_grad;
  const ForwardPass pass = Forward(batch);
  return {pass.targets, pass.trained};
}

UpdateStats Trainer::Update(const std::vector<SampledSequence>& samples, std::vector<double>* priorities) {
  const auto& learner = config_.learner();
  const auto& replay = config_.replay();
  ForwardPass pass = Forward(samples);
  const Batch& batch = pass.batch;
  const torch::Tensor& q = pass.q;
  const int b = static_cast<int>(samples.size());
  const int steps = pass.steps;
  const torch::Tensor target_tensor = torch::from_blob(pass.targets.data(), {steps, b}).clone();
  const torch::Tensor mask = torch::from_blob(pass.trained.data(), {steps, b}).clone();
  const torch::Tensor weights = torch::from_blob(const_cast<float*>(batch.weights.data()), {1, b}).clone();

  const torch::Tensor taken = q.slice(0, 0, steps).gather(2, batch.actions.unsqueeze(2)).squeeze(2);  // [steps, B]
  const torch::Tensor td = target_tensor - taken;
  const torch::Tensor huber =
      torch::nn::functional::huber_loss(taken, target_tensor, torch::nn::functional::HuberLossFuncOptions().reduction(torch::kNone));
  const torch::Tensor loss = (huber * mask * weights).sum() / mask.sum().clamp_min(1.0);

  model_->optimizer.zero_grad();
  loss.backward();
  const double grad_norm = torch::nn::utils::clip_grad_norm_(model_->online->parameters(), learner.max_grad_norm());
  const double loss_value = loss.item<double>();
  if (!std::isfinite(loss_value) || !std::isfinite(grad_norm)) {
    model_->optimizer.zero_grad();
    ++skipped_updates_;
    UpdateStats skipped;
    skipped.applied = false;
    skipped.loss = loss_value;
    return skipped;
  }
  model_->optimizer.step();
  ++updates_;
  ApplyLearningRate();
  if (updates_ % learner.target_update_period() == 0) model_->target->FromFlat(layout_, model_->online->ToFlat(layout_));

  // Priorities from |delta| over each sequence's trained steps.
  const torch::Tensor abs_td = (td.detach().abs() * mask).contiguous();
  const auto a = abs_td.accessor<float, 2>();
  const auto m = mask.accessor<float, 2>();
  priorities->assign(b, 0.0);
  double total_abs = 0, count = 0;
  for (int j = 0; j < b; ++j) {
    double max_abs = 0, sum = 0, n = 0;
    for (int t = 0; t < steps; ++t) {
      if (m[t][j] == 0) continue;
      max_abs = std::max<double>(max_abs, a[t][j]);
      sum += a[t][j];
      ++n;
    }
    const double mean_abs = n > 0 ? sum / n : 0;
    (*priorities)[j] = replay.priority_eta() * max_abs + (1 - replay.priority_eta()) * mean_abs;
    total_abs += sum;
    count += n;
  }
  UpdateStats stats;
  stats.loss = loss_value;
  stats.mean_q = (taken.detach() * mask).sum().item<double>() / std::max(1.0, count);
  stats.mean_abs_td = count > 0 ? total_abs / count : 0;
  return stats;
}

std::vector<float> Trainer::OnlineWeights() const { return model_->online->ToFlat(layout_); }

void Trainer::SetWeights(const std::vector<float>& online, const std::vector<float>& target) {
  model_->online->FromFlat(layout_, online);
  model_->target->FromFlat(layout_, target);
}

std::vector<float> Trainer::QValues(const std::vector<float>& observations, int steps) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor obs =
      torch::from_blob(const_cast<float*>(observations.data()), {steps, 1, config_.network().input_size()}).clone();
  const torch::Tensor q = std::get<0>(model_->online->forward(obs, model_->online->InitialState(1))).contiguous();
  return std::vector<float>(q.data_ptr<float>(), q.data_ptr<float>() + q.numel());
}

bool Trainer::Save(const std::string& path, std::string* error) const { return Write(path, true, error); }

bool Trainer::SaveModel(const std::string& path, std::string* error) const { return Write(path, false, error); }

bool Trainer::Write(const std::string& path, bool with_training_state, std::string* error) const {
  const std::string temporary = common::TemporaryPathFor(path);
  try {
    torch::serialize::OutputArchive archive;
    torch::serialize::OutputArchive online;
    model_->online->save(online);
    archive.write("online", online);
    archive.write("layout_hash", torch::tensor(static_cast<int64_t>(layout_.hash())));
    std::string config_text;
    google::protobuf::TextFormat::PrintToString(config_, &config_text);
    archive.write("config", c10::IValue(config_text));
    archive.write("commit", c10::IValue(common::BuildCommit()));
    archive.write("config_hash", c10::IValue(common::ConfigHash(config_)));
    if (with_training_state) {
      torch::serialize::OutputArchive target, optimizer;
      model_->target->save(target);
      model_->optimizer.save(optimizer);
      archive.write("target", target);
      archive.write("optimizer", optimizer);
      archive.write("updates", torch::tensor(updates_));
    }
    archive.save_to(temporary);
  } catch (const c10::Error& e) {
    *error = path + ": cannot write checkpoint (" + OneLine(e.what_without_backtrace()) + ")";
    return false;
  }
  return common::CommitFile(temporary, path, error);
}

bool Trainer::Load(const std::string& path, std::string* error) {
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(path);
    torch::Tensor hash, updates;
    archive.read("layout_hash", hash);
    if (static_cast<uint64_t>(hash.item<int64_t>()) != layout_.hash()) {
      *error = path + ": checkpoint is for another network layout (hash " +
               std::to_string(static_cast<uint64_t>(hash.item<int64_t>())) + ", config has " +
               std::to_string(layout_.hash()) + ")";
      return false;
    }
    torch::serialize::InputArchive online, target, optimizer;
    archive.read("online", online);
    archive.read("target", target);
    archive.read("optimizer", optimizer);
    model_->online->load(online);
    model_->target->load(target);
    model_->optimizer.load(optimizer);
    archive.read("updates", updates);
    updates_ = updates.item<int64_t>();
    ApplyLearningRate();  // a resumed run continues its schedule, not the saved step size
  } catch (const c10::Error& e) {
    *error = path + ": not a readable lsnav checkpoint (" + OneLine(e.what_without_backtrace()) + ")";
    return false;
  } catch (const std::exception& e) {  // torch's script reader throws its own (found by fuzzing)
    *error = path + ": not a readable lsnav checkpoint (" + OneLine(e.what()) + ")";
    return false;
  }
  return true;
}

}  // namespace lsnav::learner
