#include "learner/learning_rate_schedule.h"

#include <gtest/gtest.h>

namespace lsnav::learner {
namespace {

proto::LearnerOptions Options(double initial, double final_rate, int64_t decay_updates) {
  proto::LearnerOptions options;
  options.set_learning_rate(initial);
  options.set_final_learning_rate(final_rate);
  options.set_learning_rate_decay_updates(decay_updates);
  return options;
}

TEST(LearningRateSchedule, WithoutADecayTheRateIsConstant) {
  const LearningRateSchedule schedule(Options(1e-3, 1e-4, 0));
  EXPECT_DOUBLE_EQ(schedule.At(0, 0), 1e-3);
  EXPECT_DOUBLE_EQ(schedule.At(1'000'000, 1), 1e-3);
}

TEST(LearningRateSchedule, FallsLinearlyToTheFinalRateThenHoldsIt) {
  const LearningRateSchedule schedule(Options(1e-3, 1e-4, 1000));
  EXPECT_DOUBLE_EQ(schedule.At(0, 0.9), 1e-3);  // counted in updates, whatever the budget says
  EXPECT_NEAR(schedule.At(500, 0), 5.5e-4, 1e-12);
  EXPECT_NEAR(schedule.At(1000, 0), 1e-4, 1e-12);
  EXPECT_NEAR(schedule.At(50'000, 0), 1e-4, 1e-12);
}

TEST(LearningRateSchedule, OverAShareOfTheBudgetItFollowsTheBudgetNotTheUpdates) {
  proto::LearnerOptions options = Options(1e-3, 1e-4, 0);
  options.set_learning_rate_decay_budget(0.8);
  const LearningRateSchedule schedule(options);
  EXPECT_DOUBLE_EQ(schedule.At(1'000'000, 0), 1e-3);
  EXPECT_NEAR(schedule.At(7, 0.4), 5.5e-4, 1e-12);
  EXPECT_NEAR(schedule.At(7, 0.8), 1e-4, 1e-12);
  EXPECT_NEAR(schedule.At(7, 1), 1e-4, 1e-12);
}

}  // namespace
}  // namespace lsnav::learner
