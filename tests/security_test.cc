// DDS Security end to end: a learner and two actors with the credentials
// deploy/security/make-keys.sh makes, against a peer with none and a credentialed actor
// that tries what an actor may not (tests/distributed_fixture.h runs the processes).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <thread>

#include "common/config/experiment_config.h"
#include "common/config/security_keys.h"
#include "common/math/wall_clock.h"
#include "common/transport/hostile_peer.h"
#include "common/transport/schema_version.h"
#include "common/transport/transport_test_util.h"
#include "tests/distributed_fixture.h"
#include "tests/run_process.h"

namespace lsnav::tests {
namespace {

class DdsSecurity : public Distributed {
 protected:
  void SetUp() override {
    Distributed::SetUp();
    keys_ = dir_ + "/keys";
    const ProcessResult made = Execute("deploy/security/make-keys.sh --out " + keys_ + " --domain " +
                                       std::to_string(kDomain) + " --days 1 2>&1");
    ASSERT_EQ(made.exit_code, 0) << made.out;
  }
  proto::SecurityOptions Credentials(const std::string& role) const { return common::SecurityKeys(keys_, role); }
  // As --set flags, with 127.0.0.1 as initial peer, as deploy/node.sh gives both roles
  // in the secure multi-host mode.
  std::vector<std::string> Flags(const std::string& role) const {
    std::vector<std::string> flags = common::SecurityOverrides(Credentials(role));
    flags.insert(flags.end(), {"--set", "transport.initial_peers=127.0.0.1"});
    return flags;
  }
  std::string keys_;
};

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

TEST_F(DdsSecurity, StrangersCannotInjectOrReadAndActorsCannotPublishWeights) {
  ChildProcess* learner = Learner(Flags("learner"));
  ChildProcess* actor0 = Actor(0, 2, Flags("actor"));
  ChildProcess* actor1 = Actor(1, 2, Flags("actor"));
  ASSERT_TRUE(common::WaitFor(
      [&] { return ActorStatus(0).weights_applied() >= 3 && ActorStatus(1).weights_applied() >= 3; }, 60))
      << Log("learner.log") << Log("actor_0.log");

  // A peer with no credentials, speaking every lsnav topic in the run's partition.
  std::string error;
  auto stranger = common::HostilePeer::Create(LoopbackTransport(), experiment_, &error);
  ASSERT_NE(stranger, nullptr) << error;
  // A peer holding the actors' credentials: it authenticates, so what it lacks is permission.
  proto::TransportOptions actor_transport = LoopbackTransport();
  *actor_transport.mutable_security() = Credentials("actor");
  auto rogue_actor = common::HostilePeer::Create(actor_transport, experiment_, &error);
  ASSERT_NE(rogue_actor, nullptr) << error;
  const std::vector<std::string>& refused = rogue_actor->RefusedEndpoints();
  EXPECT_TRUE(Contains(refused, "lsnav_weights writer")) << "an actor could create a weights writer";
  EXPECT_TRUE(Contains(refused, "lsnav_ingest_progress writer")) << "an actor could create a progress writer";
  EXPECT_FALSE(Contains(refused, "lsnav_weights reader")) << "the actor's grant to read weights was refused";
  EXPECT_FALSE(rogue_actor->SendWeights(experiment_, 1, 1, 1u << 30, {0.f}));

  // For 6 s the stranger sends what an actor would, under an actor id of its own, plus
  // weights and ingest progress, as fast as an actor publishes.
  proto::ExperimentConfig config;
  ASSERT_TRUE(common::LoadExperimentConfig("configs/paper.textproto", {}, &config, &error)) << error;
  const common::SequenceShape shape = common::SequenceShapeOf(config);
  const uint64_t layout = shape.layout_hash;
  constexpr uint32_t kStrangerId = 4242;
  const int64_t received_before = LearnerStatus().sequences_received_size();
  for (int i = 1; i <= 600; ++i) {
    stranger->SendSequence({experiment_, common::kSchemaVersion, layout, kStrangerId, 99, static_cast<uint64_t>(i)},
                           HonestSequence(shape));
    if (i % 50 == 0) stranger->SendWeights(experiment_, layout, 99, 1u << 30, std::vector<float>(8, 0.f));
    if (i % 50 == 0) stranger->SendProgress(experiment_, 99, {1, 2}, {1, 2});
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // A participant's readers match its own writers, so what the stranger heard is judged
  // by session: nothing but its own (99).
  for (const auto& [session, count] : stranger->WeightsHeardBySession()) {
    EXPECT_EQ(session, 99u) << "a peer without credentials read " << count << " weights samples";
  }
  for (const common::HostilePeer::ActorSession& heard : stranger->ActorSessions()) {
    EXPECT_EQ(heard.session, 99u) << "a peer without credentials read actor " << heard.actor_id << "'s sequences";
  }
  // What it sent the actors never reached them: they would have refused its weights (the
  // wrong size) and its ingest progress (a learner session they do not follow).
  for (int id : {0, 1}) {
    EXPECT_EQ(ActorStatus(id).weights_rejected_size(), 0) << "actor " << id << " was sent the stranger's weights";
    EXPECT_EQ(ActorStatus(id).progress_rejected_size(), 0) << "actor " << id << " was sent the stranger's progress";
  }
  EXPECT_FALSE(rogue_actor->WeightsHeardBySession().empty())
      << "the credentialed peer never authenticated, so its refusals prove nothing";
  EXPECT_EQ(LearnerStatus().sequences_received().count(std::to_string(kStrangerId)), 0u);
  EXPECT_EQ(LearnerStatus().sequences_received_size(), received_before);

  // The legitimate actors trained on throughout, and nothing they sent was lost.
  const uint64_t version_then = LearnerStatus().weights_version();
  ASSERT_TRUE(common::WaitFor([&] { return ActorStatus(0).weights_version() > version_then; }, 10));
  for (ChildProcess* actor : {actor0, actor1}) {
    actor->Signal(SIGINT);
    ASSERT_TRUE(actor->WaitFor(20)) << actor->name();
    EXPECT_TRUE(actor->exited_cleanly()) << actor->DescribeExit();
  }
  learner->Signal(SIGINT);
  ASSERT_TRUE(learner->WaitFor(30)) << Log("learner.log");
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary));
  for (int id : {0, 1}) {
    const proto::ActorStatus actor = ActorStatus(id);
    EXPECT_GT(actor.sequences_sent(), 100) << "actor " << id;
    EXPECT_EQ(summary.sequences_received().at(std::to_string(id)), actor.sequences_sent()) << "actor " << id;
    // ... and the learner heard the same from the actor itself, on lsnav_actor_reports.
    EXPECT_EQ(summary.sequences_sent().at(std::to_string(id)), actor.sequences_sent()) << "actor " << id;
  }
  EXPECT_EQ(summary.sequences_received().count(std::to_string(kStrangerId)), 0u);
  EXPECT_EQ(summary.sequences_rejected_size(), 0);
  const auto refused_peers = summary.dds_dropped().find("unauthenticated participant");
  EXPECT_TRUE(refused_peers != summary.dds_dropped().end() && refused_peers->second >= 1)
      << "the learner did not report the refused participant";
}

// A missing credential file is one line naming the field, before Fast DDS is asked.
TEST_F(DdsSecurity, AMissingCredentialIsNamedByItsField) {
  proto::TransportOptions transport = LoopbackTransport();
  *transport.mutable_security() = Credentials("actor");
  transport.mutable_security()->set_private_key(keys_ + "/nobody.key");
  std::string error;
  EXPECT_EQ(common::DdsParticipant::Create(transport, experiment_, "actor", &error), nullptr);
  EXPECT_EQ(error, "transport.security.private_key: cannot read '" + keys_ + "/nobody.key'");
}

}  // namespace
}  // namespace lsnav::tests
