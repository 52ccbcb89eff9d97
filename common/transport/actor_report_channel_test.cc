// Over real Fast DDS, shared memory only, on a domain and partition of this process.
#include "common/transport/actor_report_channel.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "common/transport/transport_test_util.h"

namespace lsnav::common {
namespace {

// One partition per test: a reader of an earlier test in this process, being deleted,
// must not count among the readers whose acknowledgment a last report waits for.
std::string Experiment(const std::string& test) { return "reports" + std::to_string(getpid()) + test; }

TEST(ActorReportChannel, TheNewestCountOfEverySessionArrivesAndTheLastIsMarkedStopped) {
  const std::string kExperiment = Experiment("newest");
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnlyTransport(50), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnlyTransport(50), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  auto subscriber = ActorReportSubscriber::Create(learner.get(), &error);
  auto publisher = ActorReportPublisher::Create(actor.get(), 7, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  ASSERT_NE(publisher, nullptr) << error;
  // A report before matching is not kept for later (volatile), so wait for one to land.
  ASSERT_TRUE(WaitFor([&] { return publisher->Publish(10, 3, false) && !subscriber->Latest().empty(); }));
  ASSERT_TRUE(publisher->Publish(25, 4, false));
  // The last report waits for the learner's acknowledgment, but what counts is that it
  // arrives. Both failures seen here (an acknowledgment missing for 3 s, in 1 run of 25;
  // later a report that never arrived, in 6 of 150 under load) came with Fast DDS
  // 2.9.1's intraprocess delivery, which dds_participant.cc now turns off.
  publisher->Publish(40, 5, true);
  ASSERT_TRUE(WaitFor([&] { return subscriber->Latest().begin()->second.stopped; }));
  const auto latest = subscriber->Latest();
  ASSERT_EQ(latest.size(), 1u);
  const ActorReport& report = latest.begin()->second;
  EXPECT_EQ(latest.begin()->first, std::make_pair(uint32_t{7}, actor->session()));
  EXPECT_EQ(report.actor_id, 7u);
  EXPECT_EQ(report.session, actor->session());
  EXPECT_EQ(report.sequences_sent, 40);
  EXPECT_EQ(report.weights_version, 5u);
  EXPECT_EQ(subscriber->rejections().total(), 0);
}

TEST(ActorReportChannel, ReportsOfAnotherRunOrGoingBackwardsAreRefused) {
  const std::string kExperiment = Experiment("refused");
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnlyTransport(50), kExperiment, "learner", &error);
  // Another experiment in the same partition: a misconfigured actor.
  auto stranger = DdsParticipant::Create(ShmOnlyTransport(50), "other", "actor", &error, kExperiment);
  auto actor = DdsParticipant::Create(ShmOnlyTransport(50), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(stranger, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  auto subscriber = ActorReportSubscriber::Create(learner.get(), &error);
  auto wrong_run = ActorReportPublisher::Create(stranger.get(), 1, &error);
  auto publisher = ActorReportPublisher::Create(actor.get(), 2, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  ASSERT_NE(wrong_run, nullptr) << error;
  ASSERT_NE(publisher, nullptr) << error;
  ASSERT_TRUE(WaitFor([&] {
    return wrong_run->Publish(99, 1, false) && subscriber->rejections().counts().count("experiment_id") > 0;
  }));
  ASSERT_TRUE(WaitFor([&] { return publisher->Publish(50, 1, false) && !subscriber->Latest().empty(); }));
  ASSERT_TRUE(publisher->Publish(-1, 1, false));
  publisher->Publish(20, 1, true);  // below the 50 already reported
  ASSERT_TRUE(WaitFor([&] { return subscriber->rejections().counts().count("sequences_sent") > 0 &&
                                   subscriber->rejections().counts().at("sequences_sent") >= 2; }));
  const auto latest = subscriber->Latest();
  ASSERT_EQ(latest.size(), 1u);
  EXPECT_EQ(latest.begin()->second.actor_id, 2u);
  EXPECT_EQ(latest.begin()->second.sequences_sent, 50);
  EXPECT_FALSE(latest.begin()->second.stopped);
}

}  // namespace
}  // namespace lsnav::common
