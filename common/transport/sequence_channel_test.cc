// Over real Fast DDS, shared memory only, on a domain and partition of this process.
#include "common/transport/sequence_channel.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "common/transport/dds_drops.h"
#include "common/transport/hostile_peer.h"
#include "common/transport/transport_test_util.h"

namespace lsnav::common {
namespace {

const std::string kExperiment = "seq" + std::to_string(getpid());

proto::TransportOptions ShmOnly() { return ShmOnlyTransport(10); }

SequenceShape TestShape() {
  SequenceShape shape;
  shape.length = 20;
  shape.observation_size = 74;
  shape.hidden_size = 128;
  shape.layout_hash = 99;
  shape.num_actions = 5;
  shape.max_abs_reward = 1000;
  shape.max_abs_cell = 1500;
  shape.max_priority = 1e6;
  return shape;
}

const SequenceShape kShape = TestShape();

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

// Takes sequences on a thread of its own, as the learner's ingest thread does.
class Drain {
 public:
  explicit Drain(SequenceSubscriber* subscriber)
      : thread_([this, subscriber] {
          Sequence s;
          while (!done_) {
            if (!subscriber->Take(std::chrono::milliseconds(20), &s)) continue;
            std::lock_guard<std::mutex> lock(mutex_);
            taken_.push_back(std::move(s));
          }
        }) {}
  ~Drain() {
    done_ = true;
    thread_.join();
  }
  std::vector<Sequence> taken() {
    std::lock_guard<std::mutex> lock(mutex_);
    return taken_;
  }
  size_t count() { return taken().size(); }

 private:
  std::atomic<bool> done_{false};
  std::mutex mutex_;
  std::vector<Sequence> taken_;
  std::thread thread_;
};

TEST(SequenceChannel, EverySentSequenceArrivesIntact) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, &error);
  auto publisher = SequencePublisher::Create(actor.get(), kShape, 7, 64, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  ASSERT_NE(publisher, nullptr) << error;
  Drain drain(subscriber.get());
  for (int i = 1; i <= 300; ++i) {  // several credit windows
    ASSERT_TRUE(WaitFor([&] { return publisher->HasCredit(); })) << "sequence " << i << ", taken " << publisher->taken();
    ASSERT_TRUE(publisher->Publish(Valid(static_cast<float>(i))));
  }
  ASSERT_TRUE(publisher->Flush(std::chrono::seconds(5)));
  ASSERT_TRUE(WaitFor([&] { return drain.count() == 300; }));
  float tag_sum = 0;
  for (const Sequence& s : drain.taken()) {
    tag_sum += s.rewards[0];
    EXPECT_EQ(s.policy_version, 3u);
    EXPECT_EQ(s.initial_h.size(), 128u);
    EXPECT_EQ(s.actor_id, 7u);
  }
  EXPECT_EQ(publisher->sent(), 300u);
  EXPECT_EQ(subscriber->received().at(7), 300);
  EXPECT_FLOAT_EQ(tag_sum, 300 * 301 / 2);
  EXPECT_EQ(subscriber->rejections().total(), 0);
}

TEST(SequenceChannel, ALearnerThatDoesNotTakeStopsTheActorAndLosesNothing) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, &error);
  auto publisher = SequencePublisher::Create(actor.get(), kShape, 1, 16, &error);
  EXPECT_FALSE(publisher->HasCredit());  // no learner has spoken yet
  Sequence taken;
  EXPECT_FALSE(subscriber->Take(std::chrono::milliseconds(300), &taken));  // announces the learner
  ASSERT_TRUE(WaitFor([&] { return publisher->HasCredit() && publisher->LearnerPresent(); }));
  int written = 0;
  while (publisher->HasCredit()) ASSERT_TRUE(publisher->Publish(Valid(static_cast<float>(++written))));
  EXPECT_EQ(written, 16);  // the credit window, and not one more
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(publisher->HasCredit());
  ASSERT_TRUE(subscriber->Take(std::chrono::seconds(2), &taken));
  EXPECT_EQ(taken.rewards[0], 1);
  ASSERT_TRUE(WaitFor([&] { return publisher->HasCredit(); }));  // one taken, one more allowed
  ASSERT_TRUE(publisher->Publish(Valid(static_cast<float>(++written))));
  for (int i = 2; i <= written; ++i) {
    ASSERT_TRUE(subscriber->Take(std::chrono::seconds(2), &taken));
    EXPECT_EQ(taken.rewards[0], static_cast<float>(i));
  }
  EXPECT_EQ(subscriber->received().at(1), written);
  EXPECT_FALSE(subscriber->Take(std::chrono::milliseconds(50), &taken));  // reports the last take
  ASSERT_TRUE(WaitFor([&] { return publisher->taken() == 17u; }));
}

TEST(SequenceChannel, MalformedSequencesAreCountedByReason) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, &error);
  Drain drain(subscriber.get());
  SequenceShape other_layout = kShape;
  other_layout.layout_hash = 1;
  auto foreign_layout = SequencePublisher::Create(actor.get(), other_layout, 1, 64, &error);
  auto good = SequencePublisher::Create(actor.get(), kShape, 2, 64, &error);
  ASSERT_TRUE(WaitFor([&] { return good->HasCredit() && foreign_layout->HasCredit(); }));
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
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().total() == 4 && drain.count() == 1; }));
  const auto counts = subscriber->rejections().counts();
  EXPECT_EQ(counts.at("layout_hash"), 1);
  EXPECT_EQ(counts.at("shape"), 1);
  EXPECT_EQ(counts.at("non_finite"), 2);
  // A second writer of the same session numbering from 1 again cannot speak for it...
  auto duplicate = SequencePublisher::Create(actor.get(), kShape, 2, 64, &error);
  ASSERT_TRUE(WaitFor([&] { return duplicate->HasCredit(); }));
  ASSERT_TRUE(duplicate->Publish(Valid(3)));
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().counts().count("session_writer") == 1; }));
  EXPECT_EQ(drain.count(), 1u);
  // ...but a restarted actor process is a new session, and its sequence 1 is accepted.
  auto restarted_process = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto restarted = SequencePublisher::Create(restarted_process.get(), kShape, 2, 64, &error);
  ASSERT_TRUE(WaitFor([&] { return restarted->HasCredit(); }));
  ASSERT_TRUE(restarted->Publish(Valid(4)));
  ASSERT_TRUE(WaitFor([&] { return drain.count() == 2; }));
  EXPECT_EQ(subscriber->received().at(2), 2);
}

// What Fast DDS drops before the channel sees it (findings 3 and 9 of the hostile-input
// issue): counted, and never blocking the stream for the honest actor.
// Finding 7: a peer's reliable reader that never reads cannot stop the actor, and only
// the followed learner's own reader makes credit worth using: once the learner is gone,
// a sequence written to the other readers would reach nobody who reports progress.
TEST(SequenceChannel, ASilentReaderNeitherStallsTheActorNorStandsInForTheLearner) {
  std::string error;
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto publisher = SequencePublisher::Create(actor.get(), kShape, 4, 8, &error);
  auto silent = HostilePeer::Create(ShmOnly(), kExperiment, &error);
  ASSERT_NE(publisher, nullptr) << error;
  ASSERT_NE(silent, nullptr) << error;
  ASSERT_TRUE(silent->AddSilentSequenceReader());
  const int silent_readers = 2;  // the silent one and the peer's overhearing one
  ASSERT_TRUE(WaitFor([&] { return publisher->matched() == silent_readers; }));
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  {
    Drain drain(subscriber.get());
    for (int i = 1; i <= 100; ++i) {  // 12 times the credit window and the writer's history
      ASSERT_TRUE(WaitFor([&] { return publisher->HasCredit(); })) << "sequence " << i;
      ASSERT_TRUE(publisher->Publish(Valid(static_cast<float>(i))));
    }
    ASSERT_TRUE(WaitFor([&] { return drain.count() == 100; }));
    ASSERT_TRUE(WaitFor([&] { return publisher->taken() == 100u; }));
  }
  ASSERT_TRUE(publisher->HasCredit());
  subscriber.reset();
  learner.reset();
  ASSERT_TRUE(WaitFor([&] { return publisher->matched() == silent_readers; }));
  EXPECT_FALSE(publisher->HasCredit()) << "the silent peer's readers stood in for the learner's";
  EXPECT_FALSE(publisher->LearnerPresent());
}

TEST(SequenceChannel, OversizeAndMalformedSamplesAreCountedAndTheStreamGoesOn) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnly(), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnly(), kExperiment, "actor", &error);
  auto hostile = HostilePeer::Create(ShmOnly(), kExperiment, &error);
  ASSERT_NE(hostile, nullptr) << error;
  auto subscriber = SequenceSubscriber::Create(learner.get(), kShape, &error);
  auto publisher = SequencePublisher::Create(actor.get(), kShape, 7, 64, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  Drain drain(subscriber.get());
  ASSERT_TRUE(WaitFor([&] {
    return publisher->HasCredit() && hostile->Matched(HostilePeer::Topic::kSequences) > 0 &&
           hostile->Matched(HostilePeer::Topic::kRawSequences) > 0;
  }));
  const auto before = DdsDrops::Counts();
  auto count = [&](const char* reason) {
    const auto now = DdsDrops::Counts();
    const int64_t was = before.count(reason) ? before.at(reason) : 0;
    return (now.count(reason) ? now.at(reason) : 0) - was;
  };
  // 50 MB of observations: far over the type's maximum.
  Sequence huge = Valid(1);
  huge.observations.assign(50u << 18, 1.0f);
  ASSERT_TRUE(hostile->SendSequence({kExperiment, 1, kShape.layout_hash, 9, 1, 1}, huge));
  // Truncated CDR, and a string length of 0xFFFFFFFF.
  ASSERT_TRUE(hostile->SendRawSequence({0x05, 0x00}));
  ASSERT_TRUE(hostile->SendRawSequence({0xff, 0xff, 0xff, 0xff, 'x', 'y'}));
  ASSERT_TRUE(WaitFor([&] { return count("oversize") >= 1 && count("malformed") >= 2; }, 10))
      << "oversize " << count("oversize") << ", malformed " << count("malformed");
  // The honest actor is still served, and nothing of the hostile one was taken.
  ASSERT_TRUE(publisher->Publish(Valid(2)));
  ASSERT_TRUE(WaitFor([&] { return drain.count() == 1; }));
  EXPECT_EQ(drain.taken()[0].rewards[0], 2);
  EXPECT_EQ(subscriber->received().count(9), 0u);
}

}  // namespace
}  // namespace lsnav::common
