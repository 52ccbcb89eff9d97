#include "common/peers/weights_follower.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lsnav::common {
namespace {

using Clock = WeightsFollower::Clock;
using Verdict = WeightsFollower::Verdict;
using std::chrono::seconds;

const std::vector<float> kReal{0.1f, -0.2f, 0.3f};

WeightsFollower Follower() {
  WeightsFollower::Options o;
  o.lease = seconds(10);
  o.max_updates_per_s = 1000;
  o.version_slack = 5000;
  return WeightsFollower(o);
}

TEST(WeightsFollower, FollowsTheFirstLearnerForwardAndPlausibly) {
  WeightsFollower f = Follower();
  const auto t = Clock::now();
  EXPECT_EQ(f.Offer(1, 10, 100, kReal, t), Verdict::kSwitch);
  EXPECT_EQ(f.Offer(1, 10, 150, kReal, t + seconds(1)), Verdict::kApply);
  EXPECT_EQ(f.Offer(1, 10, 150, kReal, t + seconds(1)), Verdict::kStale);
  // The poisoning: the learner's own session, version 2^64 - 2.
  EXPECT_EQ(f.Offer(1, 10, UINT64_MAX - 1, kReal, t + seconds(2)), Verdict::kVersionJump);
  EXPECT_EQ(f.Offer(1, 10, uint64_t{1} << 60, kReal, t + seconds(2)), Verdict::kVersionJump);
  // ... after which the real versions still apply.
  EXPECT_EQ(f.Offer(1, 10, 200, kReal, t + seconds(2)), Verdict::kApply);
  EXPECT_EQ(f.version(), 200u);
  // A long pause allows a longer jump: 1000/s x 60 s + 5000.
  EXPECT_EQ(f.Offer(1, 10, 60000, kReal, t + seconds(62)), Verdict::kApply);
}

TEST(WeightsFollower, DegenerateAndNonFiniteWeightsAreRefusedFromAnyone) {
  WeightsFollower f = Follower();
  const auto t = Clock::now();
  EXPECT_EQ(f.Offer(1, 10, 1, std::vector<float>(3, 0.0f), t), Verdict::kDegenerate);
  EXPECT_EQ(f.Offer(1, 10, 1, std::vector<float>(3, 0.5f), t), Verdict::kDegenerate);
  EXPECT_EQ(f.Offer(1, 10, 1, {}, t), Verdict::kDegenerate);
  EXPECT_EQ(f.Offer(1, 10, 1, {0.1f, NAN, 0.2f}, t), Verdict::kNonFinite);
  EXPECT_EQ(f.Offer(1, 10, 1, kReal, t), Verdict::kSwitch);
  EXPECT_EQ(f.Offer(1, 10, 2, std::vector<float>(3, 0.0f), t), Verdict::kDegenerate);
  EXPECT_EQ(f.version(), 1u);
}

TEST(WeightsFollower, ASecondLiveSessionIsRejectedAndAResumedLearnerFollowedAfterTheLease) {
  WeightsFollower f = Follower();
  const auto t = Clock::now();
  ASSERT_EQ(f.Offer(1, 10, 5000, kReal, t), Verdict::kSwitch);
  EXPECT_EQ(f.Offer(2, 20, 9000, kReal, t + seconds(1)), Verdict::kOtherLearner);
  EXPECT_EQ(f.Offer(1, 20, 5001, kReal, t + seconds(1)), Verdict::kOtherLearner);  // same session, other writer
  // The followed learner's other topics keep it alive.
  f.Heard(1, t + seconds(9));
  EXPECT_EQ(f.Offer(2, 20, 9000, kReal, t + seconds(15)), Verdict::kOtherLearner);
  // Silent for the lease: the resumed learner (new session, lower versions) is followed.
  EXPECT_EQ(f.Offer(3, 30, 4000, kReal, t + seconds(20)), Verdict::kSwitch);
  EXPECT_EQ(f.session(), 3u);
  EXPECT_EQ(f.version(), 4000u);
  EXPECT_EQ(f.Offer(3, 30, 4010, kReal, t + seconds(21)), Verdict::kApply);
}

TEST(WeightsFollower, AFollowedWriterThatIsGoneIsForgottenAtOnce) {
  WeightsFollower f = Follower();
  const auto t = Clock::now();
  ASSERT_EQ(f.Offer(1, 10, 500, kReal, t), Verdict::kSwitch);
  f.Forget(20);  // someone else's writer: no effect
  EXPECT_EQ(f.Offer(2, 20, 300, kReal, t + seconds(1)), Verdict::kOtherLearner);
  f.Forget(10);
  EXPECT_EQ(f.Offer(2, 20, 300, kReal, t + seconds(1)), Verdict::kSwitch);
}

}  // namespace
}  // namespace lsnav::common
