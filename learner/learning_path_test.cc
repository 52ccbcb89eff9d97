// The learning path end to end: hand-built episodes go through the actors' sequence
// builder and the trainer's own target code (double DQN, n-step, burn-in, a timeout
// inside a sequence, a terminal), and every target is checked against one computed by
// hand. The networks are set so that Q(s, a) is a known constant per action.
#include <gtest/gtest.h>

#include <map>

#include "common/config/experiment_config.h"
#include "common/nn/network_layout.h"
#include "common/rl/sequence_builder.h"
#include "learner/trainer.h"

namespace lsnav::learner {
namespace {

constexpr int kLength = 6, kOverlap = 3, kBurnIn = 2, kN = 3;
constexpr double kGamma = 0.9;
constexpr float kBootstrap = 3;  // target network's Q at the online network's argmax (below)

proto::ExperimentConfig Config() {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(
      common::kDefaultConfigPath,
      {"replay.sequence_length=" + std::to_string(kLength), "replay.sequence_overlap=" + std::to_string(kOverlap),
       "replay.burn_in=" + std::to_string(kBurnIn), "replay.n_step=" + std::to_string(kN),
       "learner.gamma=" + std::to_string(kGamma), "learner.double_dqn=true", "learner.value_rescaling=false"},
      &config, &error))
      << error;
  return config;
}

// Weights whose Q-values are `bias` for every state: everything zero but the output bias.
std::vector<float> ConstantQ(const common::NetworkLayout& layout, const std::vector<float>& bias) {
  std::vector<float> flat(layout.num_floats(), 0.0f);
  const auto& block = layout.block("output.bias");
  for (size_t a = 0; a < bias.size(); ++a) flat[block.offset + a] = bias[a];
  return flat;
}

// One episode of `steps` steps with reward 1 + index / 10 (distinct per step), cut
// short after the last (a timeout) or ended there by a terminal state.
void Feed(common::SequenceBuilder* builder, int steps, bool terminal, int hidden, int input) {
  const std::vector<float> state(hidden, 0.0f);
  builder->Begin(std::vector<float>(input, 0.0f), state, state);
  for (int i = 0; i < steps; ++i) {
    const bool last = i == steps - 1;
    builder->Add(i % 3, 1 + i / 10.0f, last && terminal, std::vector<float>(input, static_cast<float>(i + 1)), state,
                 state);
  }
  if (!terminal) builder->Truncate();
}

// G for step i of an episode of `steps` steps, by the definition: up to n rewards,
// stopping at the episode's end or at the end of the sequence (step `until`, where the
// sequence bootstraps); bootstrapped unless a terminal state was reached.
double HandTarget(int i, int steps, bool terminal, int until) {
  double g = 0, coefficient = 1;
  int k = 0;
  for (; k < kN && i + k < steps && i + k < until; ++k) {
    g += coefficient * (1 + (i + k) / 10.0);
    coefficient *= kGamma;
  }
  const bool reached_terminal = terminal && i + k == steps;
  return g + (reached_terminal ? 0.0 : coefficient * kBootstrap);
}

TEST(LearningPath, EveryValidStepIsTrainedWithItsHandComputedTarget) {
  const proto::ExperimentConfig config = Config();
  Trainer trainer(config, 1);
  const common::NetworkLayout& layout = trainer.layout();
  // Online argmax is action 1, where the target network says 3; plain DQN would take 10.
  const int actions = config.network().num_actions();
  std::vector<float> online(actions, 0.0f), target(actions, 0.0f);
  online[1] = 5;
  target[0] = 10;
  target[1] = kBootstrap;
  trainer.SetWeights(ConstantQ(layout, online), ConstantQ(layout, target));

  // Episode 0: 8 steps, then a timeout (its second sequence is padded after step 7).
  // Episode 1: 4 steps ending in a terminal state (a collision).
  const int input = config.network().input_size(), hidden = config.network().lstm_hidden_size();
  std::vector<common::Sequence> sequences;
  common::SequenceBuilder builder(kLength, kOverlap, input, [&](common::Sequence&& s) {
    sequences.push_back(std::move(s));
  });
  const std::map<int, std::pair<int, bool>> episodes = {{0, {8, false}}, {1, {4, true}}};
  std::vector<std::pair<int, int>> first_step;  // (episode, index of the sequence's step 0)
  for (const auto& [episode, shape] : episodes) {
    const size_t before = sequences.size();
    Feed(&builder, shape.first, shape.second, hidden, input);
    for (size_t k = before; k < sequences.size(); ++k) {
      first_step.push_back({episode, static_cast<int>(k - before) * (kLength - kOverlap)});
    }
  }
  ASSERT_EQ(sequences.size(), 3u);  // 0-5 and 3-7 (padded), then 0-3 (padded)
  EXPECT_TRUE(sequences[0].starts_episode);
  EXPECT_FALSE(sequences[1].starts_episode);
  EXPECT_TRUE(sequences[2].starts_episode);

  std::vector<SampledSequence> batch;
  for (size_t k = 0; k < sequences.size(); ++k) batch.push_back({static_cast<int64_t>(k), 1.0, sequences[k]});
  const Trainer::Targets targets = trainer.TargetsFor(batch);
  const int b = static_cast<int>(batch.size());

  std::map<std::pair<int, int>, int> trained;  // (episode, step) -> times trained
  for (int j = 0; j < b; ++j) {
    const auto [episode, start] = first_step[j];
    const auto [steps, terminal] = episodes.at(episode);
    for (int t = 0; t < kLength; ++t) {
      const int i = start + t;
      if (targets.trained[t * b + j] == 0) {
        // Only burn-in of a sequence that does not start its episode, and padding.
        EXPECT_TRUE((t < kBurnIn && !sequences[j].starts_episode) || i >= steps) << "sequence " << j << " t " << t;
        continue;
      }
      ASSERT_LT(i, steps) << "a padding step is trained";
      ++trained[{episode, i}];
      EXPECT_NEAR(targets.values[t * b + j], HandTarget(i, steps, terminal, start + kLength), 1e-5)
          << "episode " << episode << " step " << i << " (sequence " << j << ", t " << t << ")";
    }
  }
  // Every valid step is trained in some sequence, each episode's first burn_in steps
  // and the timed-out episode's last n - 1 included (step 5 twice: the sequences overlap
  // by more than the burn-in).
  for (const auto& [episode, shape] : episodes) {
    for (int i = 0; i < shape.first; ++i) {
      EXPECT_GE(trained[std::make_pair(episode, i)], 1) << "episode " << episode << " step " << i;
    }
  }
  EXPECT_EQ(trained[std::make_pair(0, 5)], 2);
}

}  // namespace
}  // namespace lsnav::learner
