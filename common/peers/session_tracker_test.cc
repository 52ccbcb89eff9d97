#include "common/peers/session_tracker.h"

#include <gtest/gtest.h>

#include <limits>

namespace lsnav::common {
namespace {

constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();

TEST(SessionTracker, NumbersRiseWithinTheJumpAndTheFirstMayStartAnywhere) {
  SessionTracker tracker(100, 16);
  EXPECT_EQ(tracker.Check(0, 5, 50, 50 * 100, 48000), nullptr);  // a resumed learner meets an actor mid-count
  EXPECT_EQ(tracker.Check(0, 5, 50, 50 * 100, 48001), nullptr);
  EXPECT_STREQ(tracker.Check(0, 5, 50, 50 * 100, 48001), "duplicate_or_out_of_order");
  EXPECT_STREQ(tracker.Check(0, 5, 50, 50 * 100, 47000), "duplicate_or_out_of_order");
  EXPECT_EQ(tracker.Check(0, 5, 50, 50 * 100, 48101), nullptr);  // rejected samples leave gaps
  EXPECT_STREQ(tracker.Check(0, 5, 50, 50 * 100, 48202), "sequence_jump");
}

TEST(SessionTracker, AnOverheardSessionFromAnotherWriterCannotShutItOut) {
  SessionTracker tracker(100, 16);
  ASSERT_EQ(tracker.Check(1, 9, 11, 11 * 100, 1), nullptr);
  // The hijack: the real session's id, the highest number, from another writer.
  for (int i = 0; i < 3; ++i) EXPECT_STREQ(tracker.Check(1, 9, 66, 66 * 100, kMax), "session_writer");
  // A jump from the real writer is refused without moving its count either.
  EXPECT_STREQ(tracker.Check(1, 9, 11, 11 * 100, kMax), "sequence_jump");
  for (uint64_t n = 2; n < 50; ++n) ASSERT_EQ(tracker.Check(1, 9, 11, 11 * 100, n), nullptr) << n;
}

TEST(SessionTracker, InventedSessionsAreBoundedOldestFirst) {
  SessionTracker tracker(100, 4);
  ASSERT_EQ(tracker.Check(0, 1, 1, 1 * 100, 1), nullptr);
  for (uint64_t s = 100; s < 200; ++s) {
    ASSERT_EQ(tracker.Check(0, 1, 1, 1 * 100, s - 98), nullptr);  // the real session keeps being heard
    ASSERT_EQ(tracker.Check(7, s, 2, 2 * 100, kMax), nullptr);
  }
  EXPECT_EQ(tracker.sessions(), 4u);
  EXPECT_EQ(tracker.Check(0, 1, 1, 1 * 100, 102), nullptr);  // still remembered: recently heard
  EXPECT_STREQ(tracker.Check(0, 1, 1, 1 * 100, 102), "duplicate_or_out_of_order");
}

TEST(SessionTracker, CountsWhatEachSessionHadTakenAndNothingRefused) {
  SessionTracker tracker(100, 16);
  for (uint64_t n = 1; n <= 5; ++n) ASSERT_EQ(tracker.Check(3, 1, 30, 300, n), nullptr);
  EXPECT_NE(tracker.Check(3, 1, 30, 300, 5), nullptr);    // a duplicate
  EXPECT_NE(tracker.Check(3, 1, 66, 300, 6), nullptr);    // another writer
  ASSERT_EQ(tracker.Check(3, 2, 31, 300, 40), nullptr);  // the same actor, restarted
  const auto taken = tracker.Taken();
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken.at({3, 1}), 5);
  EXPECT_EQ(taken.at({3, 2}), 1);
}

TEST(SessionTracker, OnlyTheSessionsOwnParticipantIsVouchedFor) {
  SessionTracker tracker(100, 16);
  EXPECT_FALSE(tracker.Vouches(0, 5, 500));  // nothing sent yet
  ASSERT_EQ(tracker.Check(0, 5, 50, 500, 1), nullptr);
  EXPECT_TRUE(tracker.Vouches(0, 5, 500));
  EXPECT_FALSE(tracker.Vouches(0, 5, 666));  // a forger naming the session
  EXPECT_FALSE(tracker.Vouches(1, 5, 500));  // another actor id
}

}  // namespace
}  // namespace lsnav::common
