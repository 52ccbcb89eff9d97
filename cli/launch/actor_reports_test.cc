#include "cli/launch/actor_reports.h"

#include <gtest/gtest.h>

namespace lsnav::cli::launch {
namespace {

proto::ActorStatus Actor(uint32_t id, int64_t sent, uint64_t version) {
  proto::ActorStatus status;
  status.set_actor_id(id);
  status.set_sequences_sent(sent);
  status.set_weights_version(version);
  return status;
}

TEST(ActorReports, AddOnlyWhatTheActorsKnowAndLeaveTheLearnersFigures) {
  proto::TrainingSummary summary;
  summary.set_episodes(12);
  summary.set_env_steps_per_s(2500);
  summary.set_updates_per_s(60);
  (*summary.mutable_sequences_received())["0"] = 40;
  const proto::TrainingSummary before = summary;

  AddActorReports({Actor(0, 40, 300), Actor(1, 7, 290)}, &summary);

  EXPECT_EQ(summary.sequences_sent().at("0"), 40);
  EXPECT_EQ(summary.sequences_sent().at("1"), 7);
  EXPECT_EQ(summary.actor_weights_versions().at("1"), 290u);
  EXPECT_EQ(summary.sequences_received().at("0"), 40);  // the learner's count stands
  EXPECT_EQ(summary.sequences_received().at("1"), 0);   // never heard from: shown, as zero
  proto::TrainingSummary learner_part = summary;
  learner_part.clear_sequences_sent();
  learner_part.clear_actor_weights_versions();
  learner_part.mutable_sequences_received()->erase("1");
  EXPECT_EQ(learner_part.SerializeAsString(), before.SerializeAsString());
}

}  // namespace
}  // namespace lsnav::cli::launch
