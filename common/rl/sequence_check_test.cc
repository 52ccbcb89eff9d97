#include "common/rl/sequence_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "common/config/experiment_config.h"

namespace lsnav::common {
namespace {

class SequenceCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(LoadExperimentConfig(kDefaultConfigPath, {}, &config_, &error)) << error;
    shape_ = SequenceShapeOf(config_);
  }

  // What an honest actor sends: an episode that ends in a collision at step 12.
  Sequence Honest() const {
    Sequence s;
    s.length = shape_.length;
    s.observation_size = shape_.observation_size;
    s.observations.assign(static_cast<size_t>(s.length + 1) * s.observation_size, 0.5f);
    s.actions.assign(s.length, shape_.num_actions - 1);
    s.rewards.assign(s.length, 0.0f);
    s.discounts.assign(s.length, 1.0f);
    s.valid.assign(s.length, 1);
    for (int t = 12; t < s.length; ++t) s.valid[t] = 0, s.discounts[t] = 0;
    s.rewards[12] = static_cast<float>(config_.env().reward().r_collision());
    s.discounts[12] = 0;
    s.initial_h.assign(shape_.hidden_size, -0.9f);
    s.initial_c.assign(shape_.hidden_size, 40.0f);
    return s;
  }

  const char* RejectionOf(const std::function<void(Sequence*)>& mutate) const {
    Sequence s = Honest();
    mutate(&s);
    return SequenceRejection(s, shape_);
  }

  proto::ExperimentConfig config_;
  SequenceShape shape_;
};

TEST_F(SequenceCheck, AnHonestSequenceAndTheRewardsOfEquationEightPass) {
  EXPECT_EQ(SequenceRejection(Honest(), shape_), nullptr);
  const auto& reward = config_.env().reward();
  for (double r : {reward.r_lost(), reward.r_collision(), reward.r_goal(), reward.r_false_arrival()}) {
    EXPECT_EQ(RejectionOf([r](Sequence* s) { s->rewards[3] = static_cast<float>(r); }), nullptr) << r;
  }
  // Shaping for a 1 m jump of the estimate in one decision.
  EXPECT_EQ(RejectionOf([&](Sequence* s) { s->rewards[3] = static_cast<float>(reward.distance_rate()); }), nullptr);
}

TEST_F(SequenceCheck, EachOutOfRangeFieldIsRejectedByName) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->actions[0] = 5; }), "action");  // num_actions is 5
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->actions[19] = -1; }), "action");  // padding too
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->rewards[2] = 3e38f; }), "reward");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->rewards[2] = -1e4f; }), "reward");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->discounts[1] = 1.5f; }), "discount");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->discounts[1] = -0.1f; }), "discount");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->valid[4] = 7; }), "valid");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->initial_h[0] = 1.5f; }), "lstm_state");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->initial_c[0] = 1e9f; }), "lstm_state");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->priority = 1e30f; }), "priority");
  EXPECT_STREQ(RejectionOf([inf](Sequence* s) { s->observations[7] = inf; }), "non_finite");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->rewards[0] = std::nanf(""); }), "non_finite");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->actions.pop_back(); }), "shape");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->initial_c.clear(); }), "shape");
  EXPECT_STREQ(RejectionOf([](Sequence* s) { s->observations.resize(50u << 20); }), "shape");
}

TEST_F(SequenceCheck, BoundsFollowTheConfig) {
  EXPECT_GE(shape_.max_abs_reward, std::abs(config_.env().reward().r_lost()));
  EXPECT_LT(shape_.max_abs_reward, 1e4);
  EXPECT_EQ(shape_.max_abs_cell, config_.env().max_steps());
  proto::ExperimentConfig bigger = config_;
  bigger.mutable_env()->mutable_reward()->set_r_goal(5000);
  EXPECT_EQ(SequenceShapeOf(bigger).max_abs_reward, 5000);
}

// A running step pays shaping, at most MaxShapingProgressM metres of it, and the
// near-wall penalty on top.
TEST_F(SequenceCheck, TheRewardBoundCoversTheLargestRunningStep) {
  proto::ExperimentConfig running = config_;
  auto* reward = running.mutable_env()->mutable_reward();
  reward->set_distance_rate(100);
  reward->set_near_wall_penalty(-3);
  EXPECT_NEAR(SequenceShapeOf(running).max_abs_reward, 100 * MaxShapingProgressM(running) + 3, 1e-9);
  EXPECT_GT(MaxShapingProgressM(running), running.robot().max_linear_velocity() * running.simulator().scan_period_s());
}

}  // namespace
}  // namespace lsnav::common
