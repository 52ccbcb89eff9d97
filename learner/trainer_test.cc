#include "learner/trainer.h"

#include <gtest/gtest.h>

#include "tests/temp_path.h"

#include <filesystem>
#include <fstream>
#include <cmath>
#include <random>

#include "common/config/experiment_config.h"

namespace lsnav::learner {
namespace {

proto::ExperimentConfig Config(const std::vector<std::string>& overrides = {}) {
  proto::ExperimentConfig config;
  std::string error;
  EXPECT_TRUE(common::LoadExperimentConfig(common::kDefaultConfigPath, overrides, &config, &error)) << error;
  return config;
}

// A batch where action 0 pays 1 and ends the episode; other actions pay 0 and end it.
std::vector<SampledSequence> BanditBatch(const proto::ExperimentConfig& config, std::mt19937_64* rng) {
  const int length = config.replay().sequence_length();
  const int input = config.network().input_size();
  std::uniform_real_distribution<float> u(0, 1);
  std::uniform_int_distribution<int> action(0, config.network().num_actions() - 1);
  std::vector<SampledSequence> batch;
  for (int b = 0; b < config.learner().batch_size(); ++b) {
    common::Sequence s;
    s.length = length;
    s.observation_size = input;
    for (int i = 0; i < (length + 1) * input; ++i) s.observations.push_back(u(*rng));
    for (int t = 0; t < length; ++t) {
      s.actions.push_back(action(*rng));
      s.rewards.push_back(s.actions.back() == 0 ? 1.0f : 0.0f);
      s.discounts.push_back(0.0f);
      s.valid.push_back(1);
    }
    s.initial_h.assign(config.network().lstm_hidden_size(), 0.0f);
    s.initial_c.assign(config.network().lstm_hidden_size(), 0.0f);
    batch.push_back({b, 1.0, std::move(s)});
  }
  return batch;
}

TEST(Trainer, ANonFiniteBatchIsSkippedAndLeavesTheWeightsFinite) {
  // Past ingest validation this is the trainer's own guard (finding 2 of the hostile-input
  // issue). On raw returns a reward of 3e38 overflows the loss to infinity; value rescaling
  // shrinks it to a finite 3e35, so there the poison is an infinite reward.
  const std::pair<const char*, float> cases[] = {{"learner.value_rescaling=false", 3e38f},
                                                 {"learner.value_rescaling=true", INFINITY}};
  for (const auto& [rescaling, poison] : cases) {
    SCOPED_TRACE(rescaling);
    const auto config = Config({"replay.sequence_length=12", "replay.burn_in=2", "replay.sequence_overlap=6",
                                "learner.batch_size=8", rescaling});
    Trainer trainer(config, 1);
    std::mt19937_64 rng(3);
    std::vector<double> priorities;
    ASSERT_TRUE(trainer.Update(BanditBatch(config, &rng), &priorities).applied);
    const std::vector<float> before = trainer.OnlineWeights();
    std::vector<SampledSequence> poisoned = BanditBatch(config, &rng);
    for (float& r : poisoned[0].sequence.rewards) r = poison;
    priorities.assign(3, 7.0);
    const UpdateStats stats = trainer.Update(poisoned, &priorities);
    EXPECT_FALSE(stats.applied);
    EXPECT_EQ(trainer.updates(), 1);
    EXPECT_EQ(trainer.skipped_updates(), 1);
    EXPECT_EQ(trainer.OnlineWeights(), before);
    EXPECT_EQ(priorities, std::vector<double>(3, 7.0));  // left alone
    // Training carries on from the same weights.
    EXPECT_TRUE(trainer.Update(BanditBatch(config, &rng), &priorities).applied);
    EXPECT_EQ(trainer.updates(), 2);
    for (float w : trainer.OnlineWeights()) ASSERT_TRUE(std::isfinite(w));
  }
}

TEST(Trainer, LearnsAOneStepBandit) {
  // Short sequences keep the test quick; the learning problem is the same.
  // On raw returns, so that the Q-values read as the rewards (value rescaling would give h(1)).
  const auto config = Config({"learner.learning_rate=1e-3", "replay.sequence_length=12", "replay.burn_in=2",
                              "replay.sequence_overlap=6", "learner.batch_size=16", "learner.value_rescaling=false"});
  Trainer trainer(config, 1);
  std::mt19937_64 rng(2);
  std::vector<double> priorities;
  UpdateStats first, last;
  for (int i = 0; i < 400; ++i) {
    const auto stats = trainer.Update(BanditBatch(config, &rng), &priorities);
    if (i == 0) first = stats;
    last = stats;
  }
  EXPECT_LT(last.loss, 0.1 * first.loss);
  EXPECT_EQ(priorities.size(), static_cast<size_t>(config.learner().batch_size()));
  const auto batch = BanditBatch(config, &rng);
  const std::vector<float> q = trainer.QValues(batch[0].sequence.observations, 5);
  // From step 2 on: training only ever saw states after a 2-step burn-in, never the zero state.
  for (int t = 2; t < 5; ++t) {
    EXPECT_NEAR(q[t * 5 + 0], 1.0, 0.15);
    for (int a = 1; a < 5; ++a) EXPECT_NEAR(q[t * 5 + a], 0.0, 0.15);
  }
}

TEST(Trainer, CheckpointRestoresQValuesBitForBit) {
  const auto config = Config();
  Trainer trainer(config, 1);
  std::mt19937_64 rng(3);
  std::vector<double> priorities;
  for (int i = 0; i < 3; ++i) trainer.Update(BanditBatch(config, &rng), &priorities);
  const auto path = tests::TempPath("trainer.ckpt");
  std::string error;
  ASSERT_TRUE(trainer.Save(path, &error)) << error;
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  Trainer restored(config, 99);
  const auto probe = BanditBatch(config, &rng)[0].sequence.observations;
  EXPECT_NE(restored.QValues(probe, 10), trainer.QValues(probe, 10));
  ASSERT_TRUE(restored.Load(path, &error)) << error;
  EXPECT_EQ(restored.QValues(probe, 10), trainer.QValues(probe, 10));
  EXPECT_EQ(restored.updates(), 3);
  // The optimiser state came back too: the next update is the same on both.
  const auto batch = BanditBatch(config, &rng);
  trainer.Update(batch, &priorities);
  restored.Update(batch, &priorities);
  EXPECT_EQ(restored.OnlineWeights(), trainer.OnlineWeights());
}

TEST(Trainer, StepsAtTheAnnealedLearningRateAndAResumedRunKeepsItsPlaceInTheSchedule) {
  const auto config = Config({"learner.learning_rate=1e-3", "learner.final_learning_rate=1e-4",
                              "learner.learning_rate_decay_budget=0", "learner.learning_rate_decay_updates=4"});
  Trainer trainer(config, 1);
  std::mt19937_64 rng(3);
  std::vector<double> priorities;
  EXPECT_DOUBLE_EQ(trainer.learning_rate(), 1e-3);
  for (int i = 0; i < 2; ++i) trainer.Update(BanditBatch(config, &rng), &priorities);
  EXPECT_NEAR(trainer.learning_rate(), 5.5e-4, 1e-12);
  const auto path = tests::TempPath("annealed.ckpt");
  std::string error;
  ASSERT_TRUE(trainer.Save(path, &error)) << error;
  Trainer restored(config, 1);
  ASSERT_TRUE(restored.Load(path, &error)) << error;
  EXPECT_NEAR(restored.learning_rate(), 5.5e-4, 1e-12);
  for (int i = 0; i < 3; ++i) trainer.Update(BanditBatch(config, &rng), &priorities);
  EXPECT_NEAR(trainer.learning_rate(), 1e-4, 1e-12);
}

TEST(Trainer, OverAShareOfTheBudgetTheRateFollowsTheBudgetSpent) {
  const auto config = Config({"learner.learning_rate=1e-3", "learner.final_learning_rate=1e-4",
                              "learner.learning_rate_decay_budget=0.5"});
  Trainer trainer(config, 1);
  std::mt19937_64 rng(3);
  std::vector<double> priorities;
  for (int i = 0; i < 3; ++i) trainer.Update(BanditBatch(config, &rng), &priorities);
  EXPECT_DOUBLE_EQ(trainer.learning_rate(), 1e-3);  // updates alone do not anneal it
  trainer.SetBudgetSpent(0.25);
  EXPECT_NEAR(trainer.learning_rate(), 5.5e-4, 1e-12);
  trainer.Update(BanditBatch(config, &rng), &priorities);
  EXPECT_NEAR(trainer.learning_rate(), 5.5e-4, 1e-12);
  trainer.SetBudgetSpent(0.75);
  EXPECT_NEAR(trainer.learning_rate(), 1e-4, 1e-12);
}

TEST(Trainer, CorruptOrMismatchedCheckpointIsAClearError) {
  const auto config = Config();
  const auto garbage = tests::TempPath("garbage.ckpt");
  std::ofstream(garbage) << "not a checkpoint";
  Trainer trainer(config, 1);
  std::string error;
  EXPECT_FALSE(trainer.Load(garbage, &error));
  EXPECT_EQ(error.rfind(garbage + ": not a readable lsnav checkpoint", 0), 0u) << error;
  EXPECT_FALSE(trainer.Load(tests::TempPath("missing.ckpt"), &error));

  const auto good = tests::TempPath("small.ckpt");
  Trainer small(Config({"network.lstm_hidden_size=16"}), 1);
  ASSERT_TRUE(small.Save(good, &error)) << error;
  EXPECT_FALSE(trainer.Load(good, &error));
  EXPECT_NE(error.find("checkpoint is for another network layout"), std::string::npos) << error;

  // A truncated file (a crash mid-write without the rename) is rejected too.
  std::filesystem::resize_file(good, std::filesystem::file_size(good) / 2);
  EXPECT_FALSE(small.Load(good, &error));
}

}  // namespace
}  // namespace lsnav::learner
