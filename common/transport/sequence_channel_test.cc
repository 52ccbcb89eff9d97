// Over real Fast DDS, shared memory only, on a domain and partition of this process.
#include "common/transport/sequence_channel.h"

#include <gtest/gtest.h>

#include "common/transport/transport_test_util.h"
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace lsnav::common {
namespace {

const std::string kExperiment = "seq" + std::to_string(getpid());

proto::TransportOptions ShmOnly() { return ShmOnlyTransport(10); }


const SequenceShape kShape{20, 74, 128, 99};

Sequence Valid(float tag) {
  Sequence s;
  s.length = 20;
  s.observation_size = 74;
  s.observations.assign(21 * 74, tag);
  s.actions.assign(20, 1);
  s.rewards.assign(20, tag);
  s.discounts.assign(20, 1);
  s.valid.assign(20, 1);
  s.initial_h.assign(128, 0.5f);
  s.initial_c.assign(128, 0.5f);
  s.policy_version = 3;
  return s;
}

TEST(SequenceChannel, EverySentSequenceArrivesIntact) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  std::atomic<int> arrived{0};
  std::atomic<float> tag_sum{0};
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, [&](Sequence&& s) {
    tag_sum = tag_sum + s.rewards[0];
    EXPECT_EQ(s.policy_version, 3u);
    EXPECT_EQ(s.initial_h.size(), 128u);
    ++arrived;
  }, &error);
  auto publisher = SequencePublisher::Create(actor.get(), kShape, 7, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  ASSERT_NE(publisher, nullptr) << error;
  ASSERT_TRUE(WaitFor([&] { return publisher->matched() > 0; }));
  for (int i = 1; i <= 300; ++i) ASSERT_TRUE(publisher->Publish(Valid(static_cast<float>(i))));  // past the 256-deep history
  ASSERT_TRUE(WaitFor([&] { return arrived == 300; }));
  EXPECT_EQ(publisher->sent(), 300u);
  EXPECT_EQ(subscriber->received().at(7), 300);
  EXPECT_FLOAT_EQ(tag_sum, 300 * 301 / 2);
  EXPECT_EQ(subscriber->rejections().total(), 0);
}

TEST(SequenceChannel, MalformedSequencesAreCountedByReason) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  std::atomic<int> arrived{0};
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, [&](Sequence&&) { ++arrived; }, &error);
  SequenceShape other_layout = kShape;
  other_layout.layout_hash = 1;
  auto foreign_layout = SequencePublisher::Create(actor.get(), other_layout, 1, &error);
  auto good = SequencePublisher::Create(actor.get(), kShape, 2, &error);
  ASSERT_TRUE(WaitFor([&] { return good->matched() > 0 && foreign_layout->matched() > 0; }));
  ASSERT_TRUE(foreign_layout->Publish(Valid(1)));
  Sequence short_one = Valid(1);
  short_one.rewards.pop_back();
  ASSERT_TRUE(good->Publish(short_one));
  Sequence nan = Valid(1);
  nan.observations[5] = std::nanf("");
  ASSERT_TRUE(good->Publish(nan));
  Sequence inf = Valid(1);
  inf.rewards[0] = INFINITY;
  ASSERT_TRUE(good->Publish(inf));
  ASSERT_TRUE(good->Publish(Valid(2)));
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().total() == 4 && arrived == 1; }));
  const auto counts = subscriber->rejections().counts();
  EXPECT_EQ(counts.at("layout_hash"), 1);
  EXPECT_EQ(counts.at("shape"), 1);
  EXPECT_EQ(counts.at("non_finite"), 2);
  // A restarted actor that numbers from 1 again is caught as out of order.
  auto restarted = SequencePublisher::Create(actor.get(), kShape, 2, &error);
  ASSERT_TRUE(WaitFor([&] { return restarted->matched() > 0; }));
  ASSERT_TRUE(restarted->Publish(Valid(3)));
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().counts().count("duplicate_or_out_of_order") == 1; }));
  EXPECT_EQ(arrived, 1);
}

}  // namespace
}  // namespace lsnav::common
