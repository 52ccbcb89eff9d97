// Over real Fast DDS, shared memory only (nothing leaves this host), on a domain of its own.
#include "common/transport/weights_channel.h"

#include <gtest/gtest.h>

#include "common/transport/transport_test_util.h"
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace lsnav::common {
namespace {

proto::TransportOptions ShmOnly() { return ShmOnlyTransport(150); }


// This process's experiment: parallel test processes neither share a domain nor a partition.
const std::string kExperiment = "exp" + std::to_string(getpid());
constexpr uint64_t kHash = 1234;

TEST(WeightsChannel, LateJoinerGetsTheNewestWeightsAtOnce) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  ASSERT_NE(learner, nullptr) << error;
  auto publisher = WeightsPublisher::Create(learner.get(), kHash, &error);
  ASSERT_NE(publisher, nullptr) << error;
  std::vector<float> v1(129541), v2(129541);
  for (size_t i = 0; i < v1.size(); ++i) v1[i] = 0.5f + 1e-6f * i, v2[i] = 0.25f - 1e-6f * i;
  ASSERT_TRUE(publisher->Publish(1, v1));
  ASSERT_TRUE(publisher->Publish(2, v2));

  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  ASSERT_NE(actor, nullptr) << error;
  auto subscriber = WeightsSubscriber::Create(actor.get(), kHash, 129541, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  PolicyWeights weights;
  ASSERT_TRUE(WaitFor([&] { return subscriber->TakeNewer(&weights); }));
  EXPECT_EQ(weights.version, 2u);  // keep-last 1: only the newest, never the stale v1
  EXPECT_EQ(weights.values, v2);
  EXPECT_GT(weights.publish_time_ns, 0);

  ASSERT_TRUE(publisher->Publish(3, v1));
  ASSERT_TRUE(WaitFor([&] { return subscriber->TakeNewer(&weights); }));
  EXPECT_EQ(weights.version, 3u);
  EXPECT_FALSE(subscriber->TakeNewer(&weights));  // nothing newer yet
}

TEST(WeightsChannel, AResumedLearnerIsFollowedEvenFromALowerVersion) {
  std::string error;
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto subscriber = WeightsSubscriber::Create(actor.get(), kHash, 2, &error);
  PolicyWeights weights;
  {
    auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
    auto publisher = WeightsPublisher::Create(learner.get(), kHash, &error);
    ASSERT_TRUE(publisher->Publish(500, {1, 2}));
    ASSERT_TRUE(WaitFor([&] { return subscriber->TakeNewer(&weights); }));
    ASSERT_TRUE(publisher->Publish(400, {9, 8}));  // same session, older: ignored
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(subscriber->TakeNewer(&weights));
  }
  auto resumed = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto publisher = WeightsPublisher::Create(resumed.get(), kHash, &error);
  ASSERT_TRUE(publisher->Publish(300, {2, 3}));  // from a checkpoint taken at update 300
  ASSERT_TRUE(WaitFor([&] { return subscriber->TakeNewer(&weights); }));
  EXPECT_EQ(weights.version, 300u);
  EXPECT_EQ(weights.values, std::vector<float>({2, 3}));
}

TEST(WeightsChannel, BadSamplesAreCountedAndDropped) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  auto subscriber = WeightsSubscriber::Create(actor.get(), kHash, 4, &error);
  auto right = WeightsPublisher::Create(learner.get(), kHash, &error);
  auto wrong_layout = WeightsPublisher::Create(learner.get(), kHash + 1, &error);
  ASSERT_NE(subscriber, nullptr);
  ASSERT_TRUE(WaitFor([&] { return right->matched() > 0 && wrong_layout->matched() > 0; }));
  // One at a time: with keep-last 1 a newer sample may replace one not yet read,
  // which is what weights want but would hide a rejection from this count.
  ASSERT_TRUE(wrong_layout->Publish(7, {1, 2, 3, 4}));
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().total() == 1; }));
  ASSERT_TRUE(right->Publish(8, {1, 2, 3}));  // wrong shape
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().total() == 2; }));
  ASSERT_TRUE(right->Publish(9, {1, 2, std::nanf(""), 4}));
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().total() == 3; }));
  PolicyWeights weights;
  EXPECT_FALSE(subscriber->TakeNewer(&weights));  // nothing trusted so far
  ASSERT_TRUE(right->Publish(10, {1, 2, 3, 4}));
  ASSERT_TRUE(WaitFor([&] { return subscriber->TakeNewer(&weights); }));
  EXPECT_EQ(weights.version, 10u);
  const auto counts = subscriber->rejections().counts();
  EXPECT_EQ(counts.at("layout_hash"), 1);
  EXPECT_EQ(counts.at("shape"), 1);
  EXPECT_EQ(counts.at("non_finite"), 1);
}

TEST(WeightsChannel, ExperimentsAreIsolated) {
  std::string error;
  auto other = DdsParticipant::Create(ShmOnly(), kExperiment + "-other", "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  ASSERT_NE(other, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  auto foreign = WeightsPublisher::Create(other.get(), kHash, &error);
  auto subscriber = WeightsSubscriber::Create(actor.get(), kHash, 2, &error);
  ASSERT_TRUE(foreign->Publish(1, {1, 2}));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(foreign->matched(), 0);  // another partition: never matched
  PolicyWeights weights;
  EXPECT_FALSE(subscriber->TakeNewer(&weights));
}

}  // namespace
}  // namespace lsnav::common
