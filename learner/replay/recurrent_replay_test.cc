#include "learner/replay/recurrent_replay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <thread>

#include "learner/replay/rate_limiter.h"
#include "learner/replay/sum_tree.h"

namespace lsnav::learner {
namespace {

using std::chrono::milliseconds;

proto::ReplayOptions Options(int capacity, int min_size, double spi, double tolerance) {
  proto::ReplayOptions o;
  o.set_capacity_sequences(capacity);
  o.set_min_size_to_sample(min_size);
  o.set_samples_per_insert(spi);
  o.set_samples_per_insert_tolerance(tolerance);
  o.set_priority_exponent(1.0);
  o.set_importance_exponent(0.6);
  o.set_priority_eta(0.9);
  return o;
}

common::Sequence Tagged(float tag, float priority = -1) {
  common::Sequence s;
  s.length = 1;
  s.observation_size = 1;
  s.observations = {tag, tag};
  s.actions = {0};
  s.rewards = {tag};
  s.discounts = {1};
  s.valid = {1};
  s.priority = priority;
  return s;
}

TEST(SumTree, SamplingFrequenciesMatchPriorities) {
  SumTree tree(5);
  const std::vector<double> priorities = {1, 2, 3, 4, 0};
  for (int i = 0; i < 5; ++i) tree.Set(i, priorities[i]);
  EXPECT_DOUBLE_EQ(tree.Total(), 10);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, tree.Total());
  std::vector<int> counts(5, 0);
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++counts[tree.Find(u(rng))];
  double chi2 = 0;
  for (int i = 0; i < 4; ++i) {
    const double expected = n * priorities[i] / 10;
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  EXPECT_EQ(counts[4], 0);
  EXPECT_LT(chi2, 16.3);  // chi-square, 3 degrees of freedom, p = 0.001
}

TEST(RecurrentReplay, EvictsOldestFirst) {
  RecurrentReplay replay(Options(3, 1, 1e9, 1e9));
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(replay.Insert(Tagged(i), milliseconds(10)));
  EXPECT_EQ(replay.size(), 3);
  std::vector<SampledSequence> batch;
  ASSERT_TRUE(replay.Sample(300, milliseconds(10), &batch));
  std::map<float, int> seen;
  for (const auto& s : batch) ++seen[s.sequence.rewards[0]];
  EXPECT_EQ(seen.count(0), 0u);
  EXPECT_EQ(seen.count(1), 0u);
  EXPECT_GT(seen[2], 0);
  EXPECT_GT(seen[4], 0);
}

TEST(RecurrentReplay, PriorityUpdatesSteerSamplingAndWeights) {
  RecurrentReplay replay(Options(4, 1, 1e9, 1e9));
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(replay.Insert(Tagged(i, 1.0f), milliseconds(10)));
  std::vector<SampledSequence> batch;
  ASSERT_TRUE(replay.Sample(8, milliseconds(10), &batch));
  std::vector<int64_t> keys;
  std::vector<double> priorities;
  for (const auto& s : batch) {
    keys.push_back(s.key);
    priorities.push_back(s.sequence.rewards[0] == 3 ? 97.0 : 1.0);
  }
  replay.UpdatePriorities(keys, priorities);
  ASSERT_TRUE(replay.Sample(1000, milliseconds(10), &batch));
  int threes = 0;
  double weight_three = 0, weight_other = 0;
  for (const auto& s : batch) {
    if (s.sequence.rewards[0] == 3) ++threes, weight_three = s.weight;
    else weight_other = s.weight;
  }
  EXPECT_GT(threes, 900);  // 97 / 100 of the mass, if key 3 was in the first batch
  EXPECT_LT(weight_three, weight_other);  // frequent samples get smaller importance weights
  EXPECT_DOUBLE_EQ(std::max(weight_three, weight_other), 1.0);
}

TEST(RecurrentReplay, ANewSequencesPriorityForgetsAnOldHugeErrorAtTheDecayRate) {
  for (double decay : {1.0, 0.5}) {
    proto::ReplayOptions options = Options(8, 1, 1e9, 1e9);
    options.set_new_priority_decay(decay);
    RecurrentReplay replay(options);
    ASSERT_TRUE(replay.Insert(Tagged(0), milliseconds(10)));
    EXPECT_EQ(replay.new_sequence_priority(), 1.0);
    replay.UpdatePriorities({0}, {100.0});  // one r_lost-sized TD error
    EXPECT_EQ(replay.new_sequence_priority(), 100.0);
    for (int update = 0; update < 4; ++update) replay.UpdatePriorities({0}, {2.0});
    // 1: pinned at the all-time maximum; 0.5: 100 / 2^4 = 6.25, still above the batch's 2.
    EXPECT_EQ(replay.new_sequence_priority(), decay == 1.0 ? 100.0 : 6.25) << decay;
    for (int update = 0; update < 10; ++update) replay.UpdatePriorities({0}, {2.0});
    EXPECT_EQ(replay.new_sequence_priority(), decay == 1.0 ? 100.0 : 2.0) << decay;
    replay.UpdatePriorities({99}, {1000.0});  // an evicted key changes nothing
    EXPECT_EQ(replay.new_sequence_priority(), decay == 1.0 ? 100.0 : 2.0) << decay;
  }
}

TEST(RateLimiter, KeepsTheSampleToInsertRatioWithinItsBuffer) {
  RateLimiter limiter(4, 2, 8);
  EXPECT_FALSE(limiter.CanSample(1));  // below min_size
  limiter.Inserted();
  limiter.Inserted();
  EXPECT_TRUE(limiter.CanSample(8));
  EXPECT_FALSE(limiter.CanSample(9));  // 9 samples ahead of 0 expected > buffer 8
  limiter.Sampled(8);
  EXPECT_TRUE(limiter.CanInsert());
  for (int i = 0; i < 4; ++i) limiter.Inserted();  // expected 16, lead -8
  EXPECT_FALSE(limiter.CanInsert());  // one more would lag by 12 > 8
  limiter.Sampled(4);
  EXPECT_TRUE(limiter.CanInsert());
}

TEST(RecurrentReplay, BlockedInsertResumesWhenTheLearnerSamples) {
  RecurrentReplay replay(Options(100, 1, 2, 1));
  ASSERT_TRUE(replay.Insert(Tagged(0), milliseconds(10)));
  ASSERT_TRUE(replay.Insert(Tagged(1), milliseconds(10)));  // lead -2: a third would be -4 < -2
  EXPECT_FALSE(replay.Insert(Tagged(2), milliseconds(20)));
  std::thread learner([&] {
    std::vector<SampledSequence> batch;
    std::this_thread::sleep_for(milliseconds(50));
    EXPECT_TRUE(replay.Sample(2, milliseconds(100), &batch));
  });
  EXPECT_TRUE(replay.Insert(Tagged(2), milliseconds(2000)));
  learner.join();
  replay.Close();
  std::vector<SampledSequence> batch;
  EXPECT_FALSE(replay.Sample(1, milliseconds(2000), &batch));  // closed: returns at once
}

TEST(RecurrentReplay, MemoryIsBoundedByCapacity) {
  RecurrentReplay replay(Options(10, 1, 1e9, 1e9));
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(replay.Insert(Tagged(i), milliseconds(10)));
  EXPECT_EQ(replay.size(), 10);
  // Each tagged sequence holds 4 floats, one int32 action and one validity byte.
  EXPECT_EQ(replay.payload_bytes(), 10 * (4 * 4 + 4 + 1));
}

}  // namespace
}  // namespace lsnav::learner
