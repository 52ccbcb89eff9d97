#include "actors/actor/distributed_actor.h"

#include <spdlog/spdlog.h>

#include <future>

#include "common/cli/json_output.h"
#include "common/nn/network_layout.h"
#include "common/transport/actor_report_channel.h"
#include "common/transport/dds_drops.h"
#include "common/transport/episode_stats_channel.h"
#include "common/transport/sequence_channel.h"
#include "common/transport/weights_channel.h"

namespace lsnav::actors {

// The channels as the loop's weights source and experience sink. Members in dependency
// order: the loop, destroyed first, uses the channels, which use the participant.
struct DistributedActor::Impl : public WeightsSource, public ExperienceSink {
  proto::ExperimentConfig config;
  std::string status_path;
  std::unique_ptr<common::DdsParticipant> participant;
  std::unique_ptr<common::WeightsSubscriber> weights;
  std::unique_ptr<common::SequencePublisher> sequences;
  std::unique_ptr<common::EpisodeStatsPublisher> stats;
  std::unique_ptr<common::ActorReportPublisher> reports;
  std::unique_ptr<ActorLoop> loop;

  bool TakeNewer(common::PolicyWeights* w) override { return weights->TakeNewer(w); }
  bool WaitForNewer(std::chrono::milliseconds timeout) override { return weights->WaitForNewer(timeout); }

  bool LearnerPresent() const override { return sequences->LearnerPresent(); }
  bool HasRoom() override { return sequences->HasCredit(); }
  bool WaitForRoom(std::chrono::milliseconds timeout) override { return sequences->WaitForCredit(timeout); }
  bool Send(const common::Sequence& sequence) override { return sequences->Publish(sequence); }
  // A record written while no learner's reader is matched is lost (volatile), so it waits.
  bool SendEpisode(const proto::EpisodeRecord& record, const proto::Trajectory&) override {
    return stats->matched() > 0 && sequences->LearnerPresent() && stats->Publish(record);
  }
  bool Flush(std::chrono::milliseconds timeout) override { return sequences->Flush(timeout); }

  proto::ActorStatus Status() const {
    proto::ActorStatus status = loop->status();
    status.set_session(participant->session());
    status.set_sequences_sent(static_cast<int64_t>(sequences->sent()));
    status.set_sequences_taken(static_cast<int64_t>(sequences->taken()));
    for (const auto& [reason, count] : weights->rejections().counts()) (*status.mutable_weights_rejected())[reason] = count;
    for (const auto& [reason, count] : common::DdsDrops::Counts()) (*status.mutable_dds_dropped())[reason] = count;
    for (const auto& [reason, count] : sequences->rejections().counts()) {
      (*status.mutable_progress_rejected())[reason] = count;
    }
    return status;
  }

  // The status file (if asked for) and the learner both hear what was sent; `stopped`
  // marks the last report, made after the final flush.
  void Report(bool stopped) const {
    const proto::ActorStatus status = Status();
    reports->Publish(status.sequences_sent(), status.weights_version(), stopped);
    if (status_path.empty()) return;
    std::string error;
    if (!common::WriteJsonFile(status_path, status, &error)) spdlog::warn("{}", error);
  }
};

DistributedActor::DistributedActor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DistributedActor::~DistributedActor() = default;

std::unique_ptr<DistributedActor> DistributedActor::Create(const proto::ExperimentConfig& config,
                                                           const ActorIdentity& identity,
                                                           const std::string& status_path, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->status_path = status_path;
  // The environments (maps, start samplers, the range noise's table, each robot's first
  // scan) are most of a start's CPU, while the transport's start and discovery mostly
  // wait: built side by side, a restarted actor acts sooner (`lsnav bench restart`). The
  // loop only keeps the channels' addresses until Run. Declared after `impl`, the future
  // is joined before `impl` goes on every return.
  Impl* self = impl.get();
  std::string env_error;
  auto loop = std::async(std::launch::async, [&]() -> std::unique_ptr<ActorLoop> {
    auto maps = env::NavMap::LoadTraining(config, &env_error);
    if (maps.empty()) return nullptr;
    return std::make_unique<ActorLoop>(config, std::move(maps), identity, self, self, [self] { self->Report(false); });
  });
  const std::string name = "lsnav-actor-" + std::to_string(identity.actor_id);
  impl->participant = common::DdsParticipant::Create(config.transport(), config.experiment_id(), name, error);
  if (impl->participant == nullptr) return nullptr;
  const common::NetworkLayout layout(config.network());
  impl->weights = common::WeightsSubscriber::Create(impl->participant.get(), layout.hash(), layout.num_floats(), error);
  if (impl->weights == nullptr) return nullptr;
  impl->sequences = common::SequencePublisher::Create(impl->participant.get(), common::SequenceShapeOf(config),
                                                      identity.actor_id, config.actor().max_in_flight_sequences(),
                                                      error);
  if (impl->sequences == nullptr) return nullptr;
  impl->stats = common::EpisodeStatsPublisher::Create(impl->participant.get(), identity.actor_id, error);
  if (impl->stats == nullptr) return nullptr;
  impl->reports = common::ActorReportPublisher::Create(impl->participant.get(), identity.actor_id, error);
  if (impl->reports == nullptr) return nullptr;
  impl->loop = loop.get();
  if (impl->loop == nullptr) {
    *error = env_error;
    return nullptr;
  }
  return std::unique_ptr<DistributedActor>(new DistributedActor(std::move(impl)));
}

bool DistributedActor::Run(const std::atomic<bool>& stop, std::string* error) {
  if (impl_->loop->Run(stop, error)) {
    impl_->Report(true);
    return true;
  }
  const auto& config = impl_->config;
  *error = "lsnav-" + *error + " on domain " + std::to_string(config.transport().domain_id()) + ", experiment '" +
           config.experiment_id() + "'; is lsnav-learner running with the same config?";
  return false;
}

proto::ActorStatus DistributedActor::status() const { return impl_->Status(); }

}  // namespace lsnav::actors
