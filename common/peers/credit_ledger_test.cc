#include "common/peers/credit_ledger.h"

#include <gtest/gtest.h>

namespace lsnav::common {
namespace {

using Clock = CreditLedger::Clock;
using std::chrono::seconds;
constexpr uint64_t kLearner = 7, kWriter = 70;

TEST(CreditLedger, NoCreditUntilALearnerReportsThenMaxInFlight) {
  CreditLedger ledger(3, seconds(2));
  const auto t = Clock::now();
  EXPECT_FALSE(ledger.HasCredit());
  EXPECT_EQ(ledger.OnProgress(kLearner, kWriter, 0, t), CreditLedger::Report::kSwitched);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(ledger.HasCredit());
    ledger.OnSent();
  }
  EXPECT_FALSE(ledger.HasCredit());
  EXPECT_EQ(ledger.OnProgress(kLearner, kWriter, 2, t), CreditLedger::Report::kAccepted);
  EXPECT_EQ(ledger.settled(), 2u);
  EXPECT_TRUE(ledger.HasCredit());
}

TEST(CreditLedger, AForgedHugeCountSettlesOnlyWhatWasSent) {
  CreditLedger ledger(4, seconds(2));
  const auto t = Clock::now();
  ledger.OnProgress(kLearner, kWriter, 0, t);
  for (int i = 0; i < 4; ++i) ledger.OnSent();
  ledger.OnProgress(kLearner, kWriter, uint64_t{1} << 40, t);
  EXPECT_EQ(ledger.settled(), 4u);
  // So at most max_in_flight more go out before the learner really takes them.
  int sent = 0;
  while (ledger.HasCredit() && sent < 100) ledger.OnSent(), ++sent;
  EXPECT_EQ(sent, 4);
  // Counts never go backwards either.
  ledger.OnProgress(kLearner, kWriter, 1, t);
  EXPECT_EQ(ledger.settled(), 4u);
}

TEST(CreditLedger, ASecondLiveLearnerIsRejectedUntilTheFollowedOneFallsSilent) {
  CreditLedger ledger(2, seconds(2));
  const auto t = Clock::now();
  ledger.OnProgress(kLearner, kWriter, 0, t);
  ledger.OnSent();
  ledger.OnSent();
  EXPECT_EQ(ledger.OnProgress(99, 990, 2, t + seconds(1)), CreditLedger::Report::kOtherLearner);
  // The followed session from another writer is as foreign.
  EXPECT_EQ(ledger.OnProgress(kLearner, 990, 2, t + seconds(1)), CreditLedger::Report::kOtherLearner);
  EXPECT_FALSE(ledger.HasCredit());
  EXPECT_TRUE(ledger.LearnerPresent(t + seconds(1)));
  EXPECT_FALSE(ledger.LearnerPresent(t + seconds(3)));
  // Past the lease, a resumed learner (new session, its own count) is followed.
  EXPECT_EQ(ledger.OnProgress(99, 990, 0, t + seconds(3)), CreditLedger::Report::kSwitched);
  EXPECT_EQ(ledger.learner_session(), 99u);
  EXPECT_TRUE(ledger.HasCredit());
}

TEST(CreditLedger, ASwitchDoesNotCountTwiceWhatTheNewLearnerAlreadyTook) {
  CreditLedger ledger(5, seconds(2));
  const auto t = Clock::now();
  ledger.OnProgress(kLearner, kWriter, 0, t);
  for (int i = 0; i < 5; ++i) ledger.OnSent();
  // The old learner dies; the new one had already taken 3 of the 5 when it first reports.
  ASSERT_EQ(ledger.OnProgress(8, 80, 3, t + seconds(5)), CreditLedger::Report::kSwitched);
  EXPECT_EQ(ledger.settled(), 5u);  // all 5 written off, the 3 not counted again
  for (int i = 0; i < 5; ++i) ledger.OnSent();
  EXPECT_FALSE(ledger.HasCredit());
  // It takes the 2 in flight from before the switch and 1 new one: settled stays <= sent.
  ledger.OnProgress(8, 80, 6, t + seconds(5));
  EXPECT_EQ(ledger.settled(), 8u);
  ledger.OnProgress(8, 80, 10, t + seconds(5));
  EXPECT_EQ(ledger.settled(), 10u);
  EXPECT_TRUE(ledger.HasCredit());
}

TEST(CreditLedger, TheSameLearnerBackAfterAPauseIsNotASwitch) {
  CreditLedger ledger(2, seconds(2));
  const auto t = Clock::now();
  ledger.OnProgress(kLearner, kWriter, 0, t);
  ledger.OnSent();
  EXPECT_EQ(ledger.OnProgress(kLearner, kWriter, 1, t + seconds(10)), CreditLedger::Report::kAccepted);
  EXPECT_EQ(ledger.settled(), 1u);
}

}  // namespace
}  // namespace lsnav::common
