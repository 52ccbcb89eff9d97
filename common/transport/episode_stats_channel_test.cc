// Over real Fast DDS, shared memory only, on a domain and partition of this process.
#include "common/transport/episode_stats_channel.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <mutex>
#include <vector>

#include "common/transport/transport_test_util.h"

namespace lsnav::common {
namespace {

const std::string kExperiment = "stats" + std::to_string(getpid());

proto::EpisodeRecord Record(proto::Outcome outcome, int steps) {
  proto::EpisodeRecord r;
  r.set_map("open_room");
  r.set_seed(42);
  r.set_outcome(outcome);
  r.set_steps(steps);
  r.set_episode_return(12.5);
  r.set_path_length_m(3.25);
  r.set_shortest_path_m(3.0);
  r.set_max_health_signal(0.07);  // a field the hand-copied sample once did not carry
  r.set_spl(outcome == proto::SUCCESS ? 3.0 / 3.25 : 0.0);
  r.set_max_log10_det(-15.5);
  r.set_mean_log10_det(-17.0);
  r.set_unsafe_steps(3);
  r.set_entered_unsafe(true);
  r.set_final_position_error_m(0.02);
  return r;
}

proto::EpisodeRecord Versioned(proto::EpisodeRecord record, uint64_t policy_version) {
  record.set_policy_version(policy_version);
  return record;
}

TEST(EpisodeStatsChannel, RecordsArriveWholeAndBadOnesAreCounted) {
  std::string error;
  auto learner = DdsParticipant::Create(ShmOnlyTransport(100), kExperiment, "learner", &error);
  auto actor = DdsParticipant::Create(ShmOnlyTransport(100), kExperiment, "actor", &error);
  ASSERT_NE(learner, nullptr) << error;
  ASSERT_NE(actor, nullptr) << error;
  std::mutex mutex;
  std::vector<proto::EpisodeRecord> records;
  std::vector<EpisodeOrigin> sources;
  EpisodeLimits limits;
  limits.max_steps = 1500;
  limits.max_abs_return = 1e5;
  limits.max_path_m = 1e3;
  limits.max_name_chars = 64;
  auto subscriber = EpisodeStatsSubscriber::Create(
      learner.get(), limits,
      [&](const EpisodeOrigin& origin, const proto::EpisodeRecord& r) {
        std::lock_guard<std::mutex> lock(mutex);
        records.push_back(r);
        sources.push_back(origin);
      },
      &error);
  auto publisher = EpisodeStatsPublisher::Create(actor.get(), 3, &error);
  ASSERT_NE(subscriber, nullptr) << error;
  ASSERT_NE(publisher, nullptr) << error;
  ASSERT_TRUE(WaitFor([&] { return publisher->matched() > 0; }));
  ASSERT_TRUE(publisher->Publish(Versioned(Record(proto::SUCCESS, 120), 50)));
  proto::EpisodeRecord nan = Record(proto::LOST, 10);
  nan.set_episode_return(std::nan(""));
  ASSERT_TRUE(publisher->Publish(nan));
  ASSERT_TRUE(publisher->Publish(Record(proto::OUTCOME_UNSPECIFIED, 10)));
  proto::EpisodeRecord long_name = Record(proto::SUCCESS, 10);
  long_name.set_map(std::string(300, 'x'));  // over the limit, within the type's size
  ASSERT_TRUE(publisher->Publish(long_name));
  ASSERT_TRUE(publisher->Publish(Versioned(Record(proto::COLLISION, 7), 100)));
  auto count = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return records.size();
  };
  ASSERT_TRUE(WaitFor([&] { return count() == 2 && subscriber->rejections().total() == 3; }));
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_EQ(records[0].SerializeAsString(), Versioned(Record(proto::SUCCESS, 120), 50).SerializeAsString());
  EXPECT_EQ(records[1].outcome(), proto::COLLISION);
  EXPECT_EQ(sources[0].actor_id, 3u);
  EXPECT_EQ(records[1].policy_version(), 100u);
  EXPECT_EQ(sources[0].session, actor->session());
  EXPECT_EQ(sources[0].participant, sources[1].participant);  // one process, one participant
  EXPECT_EQ(subscriber->rejections().counts().at("episode_return"), 1);
  EXPECT_EQ(subscriber->rejections().counts().at("outcome"), 1);
  EXPECT_EQ(subscriber->rejections().counts().at("map"), 1);
}

}  // namespace
}  // namespace lsnav::common
