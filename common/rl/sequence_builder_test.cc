#include "common/rl/sequence_builder.h"

#include <gtest/gtest.h>

namespace lsnav::common {
namespace {

// Observations and states encode the episode and step that produced them.
std::vector<float> Obs(int episode, int step) { return {static_cast<float>(episode), static_cast<float>(step)}; }
std::vector<float> State(int episode, int step) { return {episode * 1000.0f + step}; }

std::vector<Sequence> Build(int length, int overlap, const std::vector<int>& episode_lengths, bool terminal = true) {
  std::vector<Sequence> out;
  SequenceBuilder builder(length, overlap, 2, [&](Sequence&& s) { out.push_back(std::move(s)); });
  for (int e = 0; e < static_cast<int>(episode_lengths.size()); ++e) {
    builder.Begin(Obs(e, 0), State(e, 0), State(e, 0));
    for (int t = 0; t < episode_lengths[e]; ++t) {
      const bool last = t + 1 == episode_lengths[e];
      builder.Add(t % 5, 1.0f, terminal && last, Obs(e, t + 1), State(e, t + 1), State(e, t + 1));
    }
    if (!terminal) builder.Truncate();
  }
  return out;
}

TEST(SequenceBuilder, OverlappingSequencesNeverCrossAnEpisode) {
  const auto sequences = Build(10, 5, {23, 7});
  for (const Sequence& s : sequences) {
    int episode = -1;
    for (int t = 0; t < s.length; ++t) {
      if (!s.valid[t]) continue;
      const int e = static_cast<int>(s.observation(t)[0]);
      if (episode < 0) episode = e;
      EXPECT_EQ(e, episode) << "sequence crosses episodes";
    }
    // Padding only at the end, with zero discount and reward.
    bool padded = false;
    for (int t = 0; t < s.length; ++t) {
      if (!s.valid[t]) padded = true;
      if (padded) {
        EXPECT_EQ(s.valid[t], 0);
        EXPECT_EQ(s.rewards[t], 0);
        EXPECT_EQ(s.discounts[t], 0);
      }
    }
  }
  // Episode 0 (23 steps): starts at 0, 5, 10 are full; 15 covers 15..22 padded. Episode 1: one padded.
  ASSERT_EQ(sequences.size(), 5u);
  EXPECT_EQ(sequences[3].observation(0)[1], 15);
  EXPECT_EQ(sequences[3].valid_steps(), 8);
  EXPECT_EQ(sequences[3].discounts[7], 0);  // the terminal step
  EXPECT_EQ(sequences[4].valid_steps(), 7);
}

TEST(SequenceBuilder, StoresTheStateAtTheSequenceStart) {
  const auto sequences = Build(10, 5, {30});
  for (const Sequence& s : sequences) {
    const int first_step = static_cast<int>(s.observation(0)[1]);
    EXPECT_EQ(s.initial_h[0], State(0, first_step)[0]);
    EXPECT_EQ(s.initial_c[0], State(0, first_step)[0]);
  }
}

TEST(SequenceBuilder, BootstrapObservationFollowsTheLastStep) {
  const auto sequences = Build(10, 5, {12}, /*terminal=*/false);  // a timeout
  ASSERT_EQ(sequences.size(), 2u);
  EXPECT_EQ(sequences[0].observation(10)[1], 10);  // the step after 0..9
  EXPECT_EQ(sequences[1].valid_steps(), 7);        // 5..11
  EXPECT_EQ(sequences[1].discounts[6], 1);         // no terminal: bootstrap
  EXPECT_EQ(sequences[1].observation(7)[1], 12);
}

}  // namespace
}  // namespace lsnav::common
