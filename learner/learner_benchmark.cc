#include "learner/learner_benchmark.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "common/math/statistics.h"
#include "common/nn/eigen_q_network.h"
#include "learner/q_network.h"
#include "learner/replay/recurrent_replay.h"
#include "learner/trainer.h"

namespace lsnav::learner {
namespace {

using Clock = std::chrono::steady_clock;

double Micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

common::Sequence RandomSequence(const proto::ExperimentConfig& config, std::mt19937_64* rng) {
  std::uniform_real_distribution<float> u(0, 1);
  const int length = config.replay().sequence_length(), input = config.network().input_size();
  common::Sequence s;
  s.length = length;
  s.observation_size = input;
  for (int i = 0; i < (length + 1) * input; ++i) s.observations.push_back(u(*rng));
  for (int t = 0; t < length; ++t) {
    s.actions.push_back(static_cast<int>(u(*rng) * config.network().num_actions()) % config.network().num_actions());
    s.rewards.push_back(u(*rng));
    s.discounts.push_back(1);
    s.valid.push_back(1);
  }
  s.initial_h.assign(config.network().lstm_hidden_size(), 0.1f);
  s.initial_c.assign(config.network().lstm_hidden_size(), 0.1f);
  return s;
}

}  // namespace

proto::LearnerBenchmark RunLearnerBenchmark(const proto::ExperimentConfig& config, int updates) {
  proto::ReplayOptions replay_options = config.replay();
  replay_options.set_samples_per_insert(1e9);  // never let the limiter block the benchmark
  replay_options.set_samples_per_insert_tolerance(1e9);
  RecurrentReplay replay(replay_options, config.seed());
  std::mt19937_64 rng(config.seed());
  for (int i = 0; i < replay_options.min_size_to_sample() + 2 * config.learner().batch_size(); ++i) {
    replay.Insert(RandomSequence(config, &rng), std::chrono::milliseconds(100));
  }
  Trainer trainer(config, config.seed());
  std::vector<SampledSequence> batch, prebuilt;
  std::vector<double> priorities;
  std::vector<int64_t> keys;
  replay.Sample(config.learner().batch_size(), std::chrono::milliseconds(100), &prebuilt);
  std::vector<double> full, bare;
  for (int i = 0; i < 3 + updates; ++i) {
    const auto t0 = Clock::now();
    replay.Sample(config.learner().batch_size(), std::chrono::milliseconds(100), &batch);
    trainer.Update(batch, &priorities);
    keys.clear();
    for (const auto& s : batch) keys.push_back(s.key);
    replay.UpdatePriorities(keys, priorities);
    const auto t1 = Clock::now();
    trainer.Update(prebuilt, &priorities);
    const auto t2 = Clock::now();
    if (i < 3) continue;  // warm-up
    full.push_back(Micros(t0, t1) / 1000);
    bare.push_back(Micros(t1, t2) / 1000);
  }
  proto::LearnerBenchmark result;
  result.set_updates(updates);
  result.set_batch_size(config.learner().batch_size());
  result.set_sequence_length(config.replay().sequence_length());
  result.set_burn_in(config.replay().burn_in());
  result.set_update_ms(common::Median(full));
  result.set_bare_update_ms(common::Median(bare));
  result.set_overhead_ratio(result.update_ms() / result.bare_update_ms());
  result.set_trained_steps_per_s(config.learner().batch_size() *
                                 (config.replay().sequence_length() - config.replay().burn_in()) /
                                 (result.update_ms() / 1000));
  result.set_torch_threads(config.learner().torch_threads());

  // Inference, batch 1, one step, the same weights in both.
  QNetwork model(config.network());
  const common::NetworkLayout layout(config.network());
  const common::EigenQNetwork eigen(layout, model->ToFlat(layout));
  std::vector<float> observation(config.network().input_size(), 0.5f), q(config.network().num_actions());
  common::LstmState state = eigen.InitialState();
  torch::NoGradGuard no_grad;
  const torch::Tensor input = torch::full({1, 1, config.network().input_size()}, 0.5f);
  QNetworkImpl::State torch_state = model->InitialState(1);
  std::vector<double> eigen_us, torch_us;
  for (int i = 0; i < 2000; ++i) {
    const auto t0 = Clock::now();
    eigen.Forward(observation.data(), &state, q.data());
    const auto t1 = Clock::now();
    auto out = model->forward(input, torch_state);
    torch_state = std::get<1>(out);
    const auto t2 = Clock::now();
    eigen_us.push_back(Micros(t0, t1));
    torch_us.push_back(Micros(t1, t2));
  }
  result.set_inference_us_eigen(common::Median(eigen_us));
  result.set_inference_us_torch(common::Median(torch_us));
  return result;
}

}  // namespace lsnav::learner
