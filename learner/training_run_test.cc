#include "learner/training_run.h"

#include <gtest/gtest.h>

namespace lsnav::learner {
namespace {

TEST(TrainingBudget, SpentIsTheShareOfWhicheverLimitEndsTheRunFirst) {
  TrainingBudget budget;
  budget.minutes = 10;
  EXPECT_DOUBLE_EQ(budget.Spent(0, 1'000'000), 0);  // no update limit: minutes alone
  EXPECT_DOUBLE_EQ(budget.Spent(150, 0), 0.25);
  EXPECT_DOUBLE_EQ(budget.Spent(900, 0), 1);  // held at the end, past it
  budget.max_updates = 1000;
  EXPECT_DOUBLE_EQ(budget.Spent(150, 500), 0.5);
  EXPECT_DOUBLE_EQ(budget.Spent(300, 100), 0.5);
}

}  // namespace
}  // namespace lsnav::learner
