// The distributed runtime end to end (tests/distributed_fixture.h).
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli/launch/child_process.h"
#include "common/cli/json_output.h"
#include "common/config/experiment_config.h"
#include "common/math/wall_clock.h"
#include "common/nn/network_layout.h"
#include "common/transport/hostile_peer.h"
#include "common/transport/schema_version.h"
#include "common/transport/sequence_channel.h"
#include "common/transport/transport_test_util.h"
#include "lsnav/proto/bench.pb.h"
#include "lsnav/proto/episode.pb.h"
#include "tests/distributed_fixture.h"
#include "tests/run_process.h"
#include "tests/temp_path.h"
#include "tests/time_scale.h"

namespace lsnav::tests {
namespace {

TEST_F(Distributed, TrainRunsALearnerAndTwoActorsAndEverySequenceSentIsReceived) {
  std::string command = std::string(LSNAV_BIN) + " train --config configs/paper.textproto --actors 2 --minutes 0.33" +
                        " --out " + dir_;
  for (const auto& a : Overrides(experiment_)) command += " " + a;
  const ProcessResult result = Execute(command + " 2>&1");
  ASSERT_EQ(result.exit_code, 0) << result.out;
  EXPECT_NE(result.out.find("updates"), std::string::npos) << "no progress line:\n" << result.out;
  EXPECT_NE(result.out.find("actor 0 exited with code 0"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("learner exited with code 0"), std::string::npos) << result.out;
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary));
  ASSERT_EQ(summary.sequences_sent_size(), 2);
  for (const std::string id : {"0", "1"}) {
    EXPECT_GT(summary.sequences_sent().at(id), 100) << "actor " << id;
    EXPECT_EQ(summary.sequences_sent().at(id), summary.sequences_received().at(id)) << "actor " << id;
    EXPECT_GT(summary.actor_weights_versions().at(id), 0u) << "actor " << id;
    const proto::ActorStatus actor = ActorStatus(std::stoi(id));
    EXPECT_GE(actor.weights_applied(), 3) << "the weights version did not rise at actor " << id;
    const std::string session = id + "/" + std::to_string(actor.session());
    ASSERT_TRUE(summary.sequences_received_by_session().count(session)) << session;
    EXPECT_EQ(summary.sequences_received_by_session().at(session), actor.sequences_sent()) << session;
    // The actor's own last report reached the learner before it exited.
    ASSERT_TRUE(summary.sequences_sent_by_session().count(session)) << session;
    EXPECT_EQ(summary.sequences_sent_by_session().at(session), actor.sequences_sent()) << session;
  }
  EXPECT_EQ(summary.sequences_received_by_session_size(), 2);
  EXPECT_EQ(summary.sequences_rejected_size(), 0);
  EXPECT_GT(summary.weights_version_final(), 0u);
  EXPECT_GT(summary.episodes(), 0);
  EXPECT_GT(summary.env_steps_per_s(), 0);
  EXPECT_GT(summary.updates_per_s(), 0);
  for (const char* file : {"config.textproto", "checkpoint.pt", "progress.csv", "episodes.jsonl", "curve.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ + "/" + file)) << file;
  }
}

TEST_F(Distributed, TrainStopsCleanlyOnSigintAndStillLosesNoSequence) {
  std::vector<std::string> args = {LSNAV_BIN, "train", "--config", "configs/paper.textproto", "--actors", "2",
                                   "--minutes", "5", "--out", dir_};
  for (const auto& a : Overrides(experiment_)) args.push_back(a);
  ChildProcess* train = Spawn("train", args, "train.log");
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().updates() > 100; }, 60)) << Log("train.log");
  train->Signal(SIGINT);
  ASSERT_TRUE(train->WaitFor(30)) << Log("train.log");
  EXPECT_TRUE(train->exited_cleanly()) << train->DescribeExit() << "\n" << Log("train.log");
  const std::string log = Log("train.log");
  EXPECT_NE(log.find("stopping: forwarding the signal"), std::string::npos) << log;
  EXPECT_NE(log.find("actor 1 exited with code 0"), std::string::npos) << log;
  EXPECT_NE(log.find("learner exited with code 0"), std::string::npos) << log;
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary));
  for (const std::string id : {"0", "1"}) {
    EXPECT_EQ(summary.sequences_sent().at(id), summary.sequences_received().at(id)) << "actor " << id;
  }
}

// What a restart does; how fast is `lsnav bench restart`'s (below), a median, as a single
// restart's time is a slow moment of a shared VM's as much as the actor's.
TEST_F(Distributed, AKilledActorRestartsActingWithTheLearnersCurrentWeights) {
  Learner({});
  Actor(0, 2);
  ChildProcess* victim = Actor(1, 2);
  ASSERT_TRUE(common::WaitFor([&] { return ActorStatus(1).env_steps() > 2000 && LearnerStatus().updates() > 100; }, 60))
      << Log("learner.log");
  victim->Signal(SIGKILL);
  ASSERT_TRUE(victim->WaitFor(5));
  const int64_t updates_at_kill = LearnerStatus().updates();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  EXPECT_GT(LearnerStatus().updates(), updates_at_kill) << "the learner stopped with the actor";
  std::filesystem::remove(ActorStatusPath(1));

  const uint64_t current = LearnerStatus().weights_version();
  const double spawned = common::WallClockSeconds();
  Actor(1, 2);
  ASSERT_TRUE(common::WaitFor([&] { return ActorStatus(1).weights_applied() > 0; }, 10 * TimeScale()))
      << Log("actor_1.log");
  const proto::ActorStatus restarted = ActorStatus(1);
  std::printf("restarted actor acting with weights v%lu (learner had v%lu) %.2f s after its spawn\n",
              static_cast<unsigned long>(restarted.weights_version()), static_cast<unsigned long>(current),
              restarted.weights_applied_at() - spawned);
  EXPECT_GE(restarted.weights_version(), current) << Log("actor_1.log");
  EXPECT_LE(restarted.ready_at(), restarted.weights_applied_at()) << "it acted before its environments were built";
  ASSERT_TRUE(common::WaitFor([&] { return ActorStatus(1).env_steps() > 0; }, 5));
}

// Issue 7: a restarted actor acts with current weights within 2 s, the median of three
// restarts beside a training learner and another actor, as a user's benchmark reads it.
TEST_F(Distributed, BenchRestartActsWithCurrentWeightsWithinTwoSecondsOfTheSpawnAtTheMedian) {
  std::string command = std::string(LSNAV_BIN) + " bench restart --config configs/paper.textproto --restarts 3 --json";
  for (const auto& a : Overrides(experiment_)) command += " " + a;
  const ProcessResult run = Execute(command);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  proto::RestartBenchmark bench;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(run.out, &bench).ok()) << run.out;
  std::printf("%s\n", run.out.c_str());
  EXPECT_EQ(bench.restarts(), 3);
  ASSERT_EQ(bench.restart_seconds_each_size(), 3);
  EXPECT_EQ(bench.stale_restarts(), 0);
  EXPECT_GT(bench.updates_while_restarting(), 0) << "the learner stopped with its actor";
  EXPECT_GT(bench.ready_seconds(), 0);
  EXPECT_LE(bench.ready_seconds(), bench.restart_seconds());
  EXPECT_LE(bench.restart_seconds(), bench.restart_seconds_max());
  EXPECT_LT(bench.restart_seconds(), 2.0);
}

// Without a launcher (compose, another host) nobody stops the actors before the learner
// ends its drain: they keep sending, and the learner must still finish on its own.
TEST_F(Distributed, ALearnerFinishesItsDrainWhileItsActorsKeepSending) {
  ChildProcess* learner = Learner({"--updates", "150"});
  ChildProcess* actor = Actor(0, 1);
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().state() == proto::LearnerStatus::DRAINING; },
                              90 * TimeScale()))
      << Log("learner.log");
  ASSERT_TRUE(learner->WaitFor(20 * TimeScale())) << "the learner did not finish its drain:\n" << Log("learner.log");
  EXPECT_TRUE(learner->exited_cleanly()) << learner->DescribeExit() << "\n" << Log("learner.log");
  EXPECT_TRUE(actor->Running());  // it was sending all along
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary));
  EXPECT_GE(summary.updates(), 150);
}

TEST_F(Distributed, AKilledLearnerResumesFromItsCheckpointAndServesTheSameActors) {
  ChildProcess* learner = Learner({"--set", "learner.checkpoint_period_s=2"});
  Actor(0, 2);
  Actor(1, 2);
  ASSERT_TRUE(common::WaitFor(
      [&] { return std::filesystem::exists(dir_ + "/checkpoint.pt") && LearnerStatus().updates() > 300; }, 90))
      << Log("learner.log");
  learner->Signal(SIGKILL);
  ASSERT_TRUE(learner->WaitFor(5));
  const int64_t actor_steps = ActorStatus(0).env_steps();
  ASSERT_TRUE(common::WaitFor([&] { return !ActorStatus(0).learner_present(); }, 10));
  EXPECT_GT(ActorStatus(0).env_steps(), actor_steps) << "the actor stopped acting without its learner";

  std::filesystem::remove(dir_ + "/status.json");
  Learner({"--resume", dir_, "--set", "learner.checkpoint_period_s=2"}, "learner_resumed.log");
  ASSERT_TRUE(common::WaitFor([&] { return Log("learner_resumed.log").find("resumed") != std::string::npos; }, 30));
  const std::string log = Log("learner_resumed.log");
  const size_t at = log.find("at update ");
  ASSERT_NE(at, std::string::npos) << log;
  const int64_t resumed_from = std::stoll(log.substr(at + 10));
  EXPECT_GT(resumed_from, 0);
  const int64_t applied_before = ActorStatus(0).weights_applied();
  // The same actor processes, never restarted, are taken from and sent weights again.
  ASSERT_TRUE(common::WaitFor(
      [&] {
        const auto status = LearnerStatus();
        return status.updates() > resumed_from + 100 && status.sequences_received().count("0") &&
               status.sequences_received().count("1") && ActorStatus(0).weights_applied() > applied_before;
      },
      60))
      << Log("learner_resumed.log");
  EXPECT_TRUE(ActorStatus(1).learner_present());
}

TEST_F(Distributed, MalformedSamplesAreCountedByReasonWhileTrainingGoesOn) {
  Learner({});
  Actor(0, 1);
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().updates() > 100; }, 60)) << Log("learner.log");
  const int64_t updates_before = LearnerStatus().updates();

  // Play misbehaving peers in the learner's partition.
  const proto::TransportOptions transport = LoopbackTransport();
  std::string error;
  auto foreign = common::DdsParticipant::Create(transport, "another-experiment", "intruder", &error, experiment_);
  auto peer = common::DdsParticipant::Create(transport, experiment_, "intruder", &error);
  ASSERT_NE(foreign, nullptr) << error;
  ASSERT_NE(peer, nullptr) << error;
  proto::ExperimentConfig config;
  ASSERT_TRUE(common::LoadExperimentConfig("configs/paper.textproto", {}, &config, &error)) << error;
  const common::SequenceShape shape = common::SequenceShapeOf(config);
  common::SequenceShape other_layout = shape;
  other_layout.layout_hash ^= 1;
  auto from_foreign = common::SequencePublisher::Create(foreign.get(), shape, 7, 64, &error);
  auto wrong_layout = common::SequencePublisher::Create(peer.get(), other_layout, 8, 64, &error);
  auto careless = common::SequencePublisher::Create(peer.get(), shape, 9, 64, &error);
  auto twin = common::SequencePublisher::Create(peer.get(), shape, 9, 64, &error);  // same actor, same session
  // The foreign one never hears the learner (its reports name another experiment), so
  // it publishes without credit, as a misbehaving peer would.
  ASSERT_TRUE(common::WaitFor([&] {
    return from_foreign->matched() > 0 && wrong_layout->HasCredit() && careless->HasCredit() && twin->HasCredit();
  }, 10));
  auto valid = [&] { return HonestSequence(shape); };
  ASSERT_TRUE(from_foreign->Publish(valid()));
  ASSERT_TRUE(wrong_layout->Publish(valid()));
  ASSERT_TRUE(careless->Publish(valid()));  // its number 1 is fine
  common::Sequence short_one = valid();
  short_one.actions.pop_back();
  ASSERT_TRUE(careless->Publish(short_one));
  common::Sequence nan = valid();
  nan.rewards[3] = std::nanf("");
  ASSERT_TRUE(careless->Publish(nan));
  ASSERT_TRUE(twin->Publish(valid()));  // actor 9's session from another writer: cannot speak for it

  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().sequences_rejected_size() == 5; }, 10))
      << Log("learner.log");
  const auto rejected = LearnerStatus().sequences_rejected();
  EXPECT_EQ(rejected.at("experiment_id"), 1);
  EXPECT_EQ(rejected.at("layout_hash"), 1);
  EXPECT_EQ(rejected.at("shape"), 1);
  EXPECT_EQ(rejected.at("non_finite"), 1);
  EXPECT_EQ(rejected.at("session_writer"), 1);
  EXPECT_EQ(LearnerStatus().sequences_received().at("9"), 1);
  // Training went on, and the real actor is still served.
  const int64_t actor_received = LearnerStatus().sequences_received().at("0");
  ASSERT_TRUE(common::WaitFor(
      [&] {
        const auto status = LearnerStatus();
        return status.updates() > updates_before + 100 && status.sequences_received().at("0") > actor_received;
      },
      30));
  EXPECT_NE(Log("learner.log").find("rejected sample #1 for layout_hash"), std::string::npos);
}

// Resident memory of process `pid`, kB (0 if gone).
int64_t RssKb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6));
  }
  return 0;
}

int64_t Count(const google::protobuf::Map<std::string, int64_t>& counts, const std::string& key) {
  const auto it = counts.find(key);
  return it == counts.end() ? 0 : it->second;
}

// The hostile-input issue's peer, over real Fast DDS during a real `lsnav train`: each
// sample kind that once crashed, poisoned, stalled or faked a run is sent, and the run
// must go on with every rejection counted and the real actor's figures intact.
TEST_F(Distributed, AHostilePeerCannotCrashPoisonStallOrFakeATrainingRun) {
  std::vector<std::string> args = {LSNAV_BIN, "train", "--config", "configs/paper.textproto", "--actors", "1",
                                   "--minutes", "1.2", "--out", dir_};
  for (const auto& a : Overrides(experiment_)) args.push_back(a);
  ChildProcess* train = Spawn("train", args, "train.log");
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().updates() > 50; }, 60 * TimeScale())) << Log("train.log");
  const std::string launch = Log("train.log");
  const size_t pid_at = launch.find("learner (pid ");
  ASSERT_NE(pid_at, std::string::npos) << launch;
  const int learner_pid = std::stoi(launch.substr(pid_at + 13));
  // The launcher suffixes the experiment id with its host and pid: read the one it runs.
  const size_t id_at = launch.find("experiment ");
  ASSERT_NE(id_at, std::string::npos) << launch;
  const std::string experiment = launch.substr(id_at + 11, launch.find(':', id_at) - id_at - 11);

  const proto::TransportOptions transport = LoopbackTransport();
  std::string error;
  // In the run's partition (an outsider can read its id from the weights).
  auto hostile = common::HostilePeer::Create(transport, experiment, &error);
  ASSERT_NE(hostile, nullptr) << error;
  ASSERT_TRUE(common::WaitFor([&] { return hostile->LearnerSession() != 0 && !hostile->ActorSessions().empty(); },
                              20 * TimeScale()))
      << "learner session " << hostile->LearnerSession() << ", actor sessions " << hostile->ActorSessions().size();
  const uint64_t learner_session = hostile->LearnerSession();
  const common::HostilePeer::ActorSession victim = hostile->ActorSessions().front();
  // Every hostile writer must reach the run's readers before it sends, or a sample written
  // first is simply never delivered (its raw writer, a participant of its own, is
  // discovered on its own time). Sequences and weights also match the peer's own readers.
  using Topic = common::HostilePeer::Topic;
  ASSERT_TRUE(common::WaitFor(
      [&] {
        return hostile->Matched(Topic::kSequences) >= 2 && hostile->Matched(Topic::kRawSequences) >= 2 &&
               hostile->Matched(Topic::kWeights) >= 2 && hostile->Matched(Topic::kProgress) >= 1 &&
               hostile->Matched(Topic::kEpisodes) >= 1;
      },
      20 * TimeScale()))
      << "raw sequences matched " << hostile->Matched(Topic::kRawSequences);

  proto::ExperimentConfig config;
  ASSERT_TRUE(common::LoadExperimentConfig("configs/paper.textproto", {}, &config, &error)) << error;
  const common::SequenceShape shape = common::SequenceShapeOf(config);
  auto honest_looking = [&] { return HonestSequence(shape); };
  const uint64_t own_session = 0xbad5e55;
  uint64_t number = 1;
  auto header = [&](uint32_t actor, uint64_t session, uint64_t n) {
    return common::HostilePeer::SequenceHeader{experiment, common::kSchemaVersion, shape.layout_hash, actor, session, n};
  };
  // 1. An action out of range, 2. a reward of 3e38, and a priority that would pin sampling.
  common::Sequence bad_action = honest_looking();
  bad_action.actions[3] = shape.num_actions;
  ASSERT_TRUE(hostile->SendSequence(header(77, own_session, number++), bad_action));
  common::Sequence huge_reward = honest_looking();
  huge_reward.rewards[2] = 3e38f;
  ASSERT_TRUE(hostile->SendSequence(header(77, own_session, number++), huge_reward));
  common::Sequence pinned = honest_looking();
  pinned.priority = 1e30f;
  ASSERT_TRUE(hostile->SendSequence(header(77, own_session, number++), pinned));
  // 6. The overheard actor session, numbered 2^64 - 1.
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(hostile->SendSequence(header(victim.actor_id, victim.session, UINT64_MAX), honest_looking()));
  }
  // 4. Weights poisoning: all zero, and plausible-looking, on the learner's own session.
  const int64_t floats = common::NetworkLayout(config.network()).num_floats();
  ASSERT_TRUE(hostile->SendWeights(experiment, shape.layout_hash, learner_session, UINT64_MAX - 1,
                                   std::vector<float>(floats, 0.0f)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::vector<float> noise(floats);
  for (int64_t i = 0; i < floats; ++i) noise[i] = 0.01f * static_cast<float>(i % 97) - 0.3f;
  ASSERT_TRUE(hostile->SendWeights(experiment, shape.layout_hash, learner_session, UINT64_MAX - 1, noise));
  // 5. Forged ingest progress: unlimited credit for the real actor.
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(hostile->SendProgress(experiment, learner_session, {victim.session}, {uint64_t{1} << 40}));
  }
  // 7. A reliable reader that never reads.
  ASSERT_TRUE(hostile->AddSilentSequenceReader());
  // 8. Forged episode records: 300 successes in the real actor's name, and garbage.
  proto::EpisodeRecord success;
  success.set_map("train");
  success.set_outcome(proto::SUCCESS);
  success.set_steps(50);
  success.set_episode_return(150);
  success.set_path_length_m(4);
  success.set_shortest_path_m(4);
  success.set_spl(1);
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(hostile->SendEpisode(experiment, victim.actor_id, victim.session, success));
  proto::EpisodeRecord garbage = success;
  garbage.set_steps(-1);
  ASSERT_TRUE(hostile->SendEpisode(experiment, 77, own_session, garbage));
  garbage = success;
  garbage.set_max_log10_det(std::nan(""));
  ASSERT_TRUE(hostile->SendEpisode(experiment, 77, own_session, garbage));
  garbage = success;
  garbage.set_spl(-5);
  ASSERT_TRUE(hostile->SendEpisode(experiment, 77, own_session, garbage));
  // 9. Malformed CDR.
  ASSERT_TRUE(hostile->SendRawSequence({0x05, 0x00}));
  ASSERT_TRUE(hostile->SendRawSequence({0xff, 0xff, 0xff, 0xff, 'x', 'y'}));
  // 3. 50 MB samples, a stream of them.
  const int64_t rss_before = RssKb(learner_pid);
  common::Sequence huge = honest_looking();
  huge.observations.assign(50u << 18, 1.0f);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(hostile->SendSequence(header(77, own_session, number++), huge));

  // The actor keeps sending past the silent reader, and the learner keeps training.
  const int64_t sent = ActorStatus(0).sequences_sent();
  const int64_t updates = LearnerStatus().updates();
  ASSERT_TRUE(common::WaitFor(
      [&] { return ActorStatus(0).sequences_sent() > sent + 200 && LearnerStatus().updates() > updates + 100; },
      30 * TimeScale()))
      << Log("train.log");
  const int64_t rss_after = RssKb(learner_pid);
  std::printf("learner RSS %ld kB before the 50 MB samples, %ld kB after\n", static_cast<long>(rss_before),
              static_cast<long>(rss_after));
  EXPECT_LT(rss_after - rss_before, 100 * 1024);

  ASSERT_TRUE(train->WaitFor(120 * TimeScale())) << Log("train.log");
  EXPECT_TRUE(train->exited_cleanly()) << train->DescribeExit() << "\n" << Log("train.log");
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary)) << Log("train.log");
  EXPECT_EQ(summary.sequences_sent().at("0"), summary.sequences_received().at("0"));
  EXPECT_EQ(summary.sequences_received().count("77"), 0u);
  EXPECT_GE(Count(summary.sequences_rejected(), "action"), 1);
  EXPECT_GE(Count(summary.sequences_rejected(), "reward"), 1);
  EXPECT_GE(Count(summary.sequences_rejected(), "priority"), 1);
  EXPECT_GE(Count(summary.sequences_rejected(), "session_writer"), 3);
  EXPECT_GE(Count(summary.dds_dropped(), "oversize"), 1);
  EXPECT_GE(Count(summary.dds_dropped(), "malformed"), 2);
  EXPECT_GE(Count(summary.episode_stats_rejected(), "steps"), 1);
  EXPECT_GE(Count(summary.episode_stats_rejected(), "max_log10_det"), 1);
  EXPECT_GE(Count(summary.episode_stats_rejected(), "spl"), 1);
  EXPECT_EQ(summary.skipped_updates(), 0);
  EXPECT_EQ(summary.weights_withheld(), 0);
  // The real actor ended on the learner's real weights, and refused the forged ones.
  const proto::ActorStatus actor = ActorStatus(0);
  EXPECT_EQ(actor.weights_version(), summary.weights_version_final());
  EXPECT_GE(Count(actor.weights_rejected(), "degenerate"), 1);
  EXPECT_GE(Count(actor.weights_rejected(), "other_learner"), 1);
  EXPECT_GE(Count(actor.progress_rejected(), "other_learner"), 1);
  // The summary's episodes, and so its success rate, are the real actor's alone.
  std::ifstream records(dir_ + "/episodes.jsonl");
  int64_t lines = 0;
  for (std::string line; std::getline(records, line);) ++lines;
  EXPECT_EQ(lines, actor.episodes());
  EXPECT_EQ(summary.episodes(), actor.episodes());
}

// The stats listener's source dies while the learner shuts down: a flood of episode
// records (from a peer the learner never vouches for, so they fill PendingEpisodes) and
// a real actor, both killed just as the learner ends its drain. Run under the sanitizers
// too (hostile_peer_sanitized): nothing the listener touches may be gone before it is.
TEST_F(Distributed, ALearnerShutsDownCleanlyWhileItsStatsSourceIsKilled) {
  ChildProcess* learner = Learner({"--log-level", "info"});
  ChildProcess* actor = Actor(0, 1);
  ChildProcess* flood = Spawn("flood", {LSNAV_EPISODE_FLOOD_BIN, std::to_string(kDomain), experiment_}, "flood.log");
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().updates() > 20; }, 60 * TimeScale())) << Log("learner.log");
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().episode_stats_rejected().count("unattributed") > 0; },
                              30 * TimeScale()))
      << "the flood never reached the learner's stats listener:\n" << Log("flood.log");
  learner->Signal(SIGTERM);  // stop training: the learner drains
  ASSERT_TRUE(common::WaitFor([&] { return LearnerStatus().state() == proto::LearnerStatus::DRAINING; },
                              20 * TimeScale()));
  learner->Signal(SIGTERM);  // end the drain: shutdown begins ...
  flood->Signal(SIGKILL);    // ... and the sources die under it
  actor->Signal(SIGKILL);
  ASSERT_TRUE(learner->WaitFor(60 * TimeScale())) << Log("learner.log");
  const std::string log = Log("learner.log");
  EXPECT_TRUE(learner->exited_cleanly()) << learner->DescribeExit() << "\n" << log;
  for (const char* report : {"AddressSanitizer", "LeakSanitizer", "runtime error"}) {
    EXPECT_EQ(log.find(report), std::string::npos) << log;
  }
  proto::TrainingSummary summary;
  ASSERT_TRUE(common::ReadJsonFile(dir_ + "/summary.json", &summary)) << log;
  EXPECT_GT(summary.episode_stats_rejected().at("unattributed"), 0);
  EXPECT_EQ(LearnerStatus().state(), proto::LearnerStatus::DONE);
}

TEST_F(Distributed, AnActorWithoutALearnerGivesUpWithOneClearLine) {
  std::string command = std::string(LSNAV_ACTOR_BIN) + " --config configs/paper.textproto --log-level warn" +
                        " --set actor.weights_timeout_s=1";
  for (const auto& a : Overrides(experiment_)) command += " " + a;
  const ProcessResult result = Execute(command);
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(CountLines(result.out), 1) << result.out;
  EXPECT_NE(result.out.find("actor.weights_timeout_s"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find(experiment_), std::string::npos) << result.out;
}

TEST_F(Distributed, BenchSystemReportsThroughputLatencyAndScaling) {
  std::string command = std::string(LSNAV_BIN) + " bench system --config configs/paper.textproto --seconds 5 --repeats 1 --json";
  for (const auto& a : Overrides(experiment_)) command += " " + a;
  const ProcessResult result = Execute(command);
  ASSERT_EQ(result.exit_code, 0) << result.out;
  const size_t json = result.out.rfind("\n{");  // the JSON line follows the logs
  ASSERT_NE(json, std::string::npos) << result.out;
  proto::SystemBenchmark bench;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(result.out.substr(json + 1), &bench).ok()) << result.out;
  ASSERT_EQ(bench.scaling_size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bench.scaling(i).actors(), std::vector<int>({1, 2, 4})[i]);
    EXPECT_GT(bench.scaling(i).env_steps_per_s(), 0);
    EXPECT_GT(bench.scaling(i).steady_env_steps_per_s(), 0);
  }
  EXPECT_GT(bench.inprocess_env_steps_per_s(), 0);
  ASSERT_EQ(bench.dds_over_inprocess_per_repeat_size(), 1);
  EXPECT_NEAR(bench.dds_over_inprocess(), bench.steady_env_steps_per_s() / bench.inprocess_steady_env_steps_per_s(),
              1e-9);
  EXPECT_NEAR(bench.dds_over_inprocess_whole_run(), bench.env_steps_per_s() / bench.inprocess_env_steps_per_s(),
              1e-9);
  EXPECT_GT(bench.weights_latency_samples(), 0);
  EXPECT_GT(bench.weights_latency_p50_ms(), 0);
  EXPECT_GE(bench.weights_latency_p99_ms(), bench.weights_latency_p50_ms());
  EXPECT_EQ(bench.actor_cpu_cores_size(), 2);
}

}  // namespace
}  // namespace lsnav::tests
