#include "learner/n_step.h"

#include <gtest/gtest.h>

namespace lsnav::learner {
namespace {

TEST(NStepTargets, HandComputedExample) {
  // One sequence of 4 steps, n = 2, gamma = 0.5; the episode ends after step 2.
  const std::vector<float> rewards = {1, 2, 4, 0};
  const std::vector<float> discounts = {1, 1, 0, 0};
  const std::vector<float> bootstrap = {10, 20, 30, 40, 50};  // V(s_0) .. V(s_4)
  const std::vector<float> valid = {1, 1, 1, 0};
  const auto g = NStepTargets(rewards, discounts, valid, bootstrap, 4, 1, 2, 0.5);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.5 * 2 + 0.25 * 30);  // r0 + g r1 + g^2 V(s2)
  EXPECT_FLOAT_EQ(g[1], 2 + 0.5 * 4 + 0.0);        // r1 + g r2, then the terminal cuts V(s3)
  EXPECT_FLOAT_EQ(g[2], 4);                         // terminal step: its reward only
  EXPECT_FLOAT_EQ(g[3], 0);                         // padding after the end
}

TEST(NStepTargets, TruncatesAtTheSequenceEndAndBootstrapsThere) {
  const std::vector<float> rewards = {1, 1, 1};
  const std::vector<float> discounts = {1, 1, 1};
  const std::vector<float> bootstrap = {0, 0, 0, 8};
  const auto g = NStepTargets(rewards, discounts, {1, 1, 1}, bootstrap, 3, 1, 3, 0.5);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.5 + 0.25 + 0.125 * 8);
  EXPECT_FLOAT_EQ(g[1], 1 + 0.5 + 0.25 * 8);  // only 2 steps left: bootstraps from s_3
  EXPECT_FLOAT_EQ(g[2], 1 + 0.5 * 8);
}

TEST(NStepTargets, BatchesAreIndependent) {
  // Time-major, batch of 2: column 1 terminates at once.
  const std::vector<float> rewards = {1, -1, 1, 5};
  const std::vector<float> discounts = {1, 0, 1, 0};
  const std::vector<float> bootstrap = {0, 0, 0, 0, 2, 9};
  const auto g = NStepTargets(rewards, discounts, {1, 1, 1, 1}, bootstrap, 2, 2, 1, 0.9);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.9 * 0);
  EXPECT_FLOAT_EQ(g[1], -1);
  EXPECT_FLOAT_EQ(g[2], 1 + 0.9 * 2);
  EXPECT_FLOAT_EQ(g[3], 5);
}

TEST(NStepTargets, AnEpisodeCutShortBootstrapsAfterItsLastRealStepNotAsTerminal) {
  // A timeout after step 1: steps 2 and 3 are padding (discount 0, valid 0), and the
  // sequence stores the observation after step 1 in row 2.
  const std::vector<float> rewards = {1, 2, 0, 0};
  const std::vector<float> discounts = {1, 1, 0, 0};
  const std::vector<float> valid = {1, 1, 0, 0};
  const std::vector<float> bootstrap = {0, 0, 6, 0, 0};
  const auto g = NStepTargets(rewards, discounts, valid, bootstrap, 4, 1, 3, 0.5);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.5 * 2 + 0.25 * 6);  // m = 2, not 3: the third step is padding
  EXPECT_FLOAT_EQ(g[1], 2 + 0.5 * 6);             // bootstrapped, not cut by the padding's discount
  EXPECT_FLOAT_EQ(g[2], 0);
}

TEST(BootstrapValues, DoubleDqnEvaluatesTheOnlineChoiceWithTheTargetNetwork) {
  const float online[] = {1, 5, 2, 0, 0, 9};  // rows x batch = 2, 3 actions
  const float target[] = {10, 3, 7, 4, 8, 6};
  EXPECT_EQ(BootstrapValues(online, target, 2, 1, 3, true), (std::vector<float>{3, 6}));
  EXPECT_EQ(BootstrapValues(online, target, 2, 1, 3, false), (std::vector<float>{10, 8}));
}

TEST(TrainedSteps, BurnInIsSkippedUnlessTheSequenceStartsItsEpisode) {
  // Time-major, batch 2: column 0 starts its episode, column 1 does not; step 3 is padding.
  const std::vector<float> valid = {1, 1, 1, 1, 1, 1, 0, 0};
  EXPECT_EQ(TrainedSteps(valid, {true, false}, 4, 2, 2), (std::vector<float>{1, 0, 1, 0, 1, 1, 0, 0}));
}

TEST(ValueRescaling, InverseUndoesIt) {
  for (double x : {-300.0, -1.0, 0.0, 0.5, 42.0, 1000.0}) {
    EXPECT_NEAR(UnrescaleValue(RescaleValue(x, 1e-3), 1e-3), x, 1e-6 * (1 + std::abs(x)));
  }
  EXPECT_NEAR(RescaleValue(3.0, 0.0), 1.0, 1e-12);
}

}  // namespace
}  // namespace lsnav::learner
