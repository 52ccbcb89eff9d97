#include "actors/actor/distributed_actor.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "actors/actor/env_runner.h"
#include "actors/actor/exploration.h"
#include "actors/actor/sequence_backlog.h"
#include "common/cli/json_output.h"
#include "common/math/wall_clock.h"
#include "common/nn/network_layout.h"
#include "common/transport/dds_drops.h"
#include "common/transport/episode_stats_channel.h"
#include "common/transport/sequence_channel.h"
#include "common/transport/weights_channel.h"

namespace lsnav::actors {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPoll = std::chrono::milliseconds(2);  // waiting; few wake-ups, well inside the latency budget
constexpr double kStatusPeriod = 1.0;  // seconds
constexpr size_t kLatencySamples = 1000;
constexpr double kPublishBurst = 8;    // sequences the pacing lets out at once
constexpr auto kFlushTimeout = std::chrono::seconds(3);
constexpr auto kAlonePause = std::chrono::milliseconds(20);

}  // namespace

struct DistributedActor::Impl {
  proto::ExperimentConfig config;
  ActorIdentity identity;
  std::string status_path;
  Clock::time_point start = Clock::now();
  std::unique_ptr<common::DdsParticipant> participant;
  std::unique_ptr<common::WeightsSubscriber> weights;
  std::unique_ptr<common::SequencePublisher> sequences;
  std::unique_ptr<common::EpisodeStatsPublisher> stats;
  std::unique_ptr<EnvRunner> runner;
  SequenceBacklog backlog{1};
  proto::ActorStatus status;
  double tokens = kPublishBurst;
  Clock::time_point last_refill = Clock::now();
  Clock::time_point last_status = Clock::now();
  bool warned_absent = false;

  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start).count(); }

  // Swaps in newer weights, if any came; between steps only.
  bool ApplyNewWeights() {
    common::ReceivedWeights received;
    if (!weights->TakeNewer(&received)) return false;
    runner->SetWeights(received.version, received.values);
    const double now = common::WallClockSeconds();
    status.set_weights_version(received.version);
    status.set_weights_applied(status.weights_applied() + 1);
    status.set_weights_applied_at(now);
    // The first weights were published before this actor joined (it got them as a late
    // joiner), so their age is not a propagation latency.
    if (status.weights_applied() > 1) {
      if (status.weights_latency_ms_size() >= static_cast<int>(kLatencySamples)) {
        status.mutable_weights_latency_ms()->erase(status.mutable_weights_latency_ms()->begin());
      }
      status.add_weights_latency_ms(now * 1e3 - received.publish_time_ns * 1e-6);
    }
    if (status.seconds_to_first_weights() < 0) {
      status.set_seconds_to_first_weights(Seconds());
      WriteStatus();  // at once: a restarted actor's start-up is measured from this
    }
    return true;
  }

  // Publishes what credit and pacing allow.
  void PublishBacklog() {
    const auto now = Clock::now();
    const double rate = config.actor().max_publish_rate_hz();
    tokens = std::min(kPublishBurst, tokens + rate * std::chrono::duration<double>(now - last_refill).count());
    last_refill = now;
    while (!backlog.empty() && tokens >= 1 && sequences->HasCredit()) {
      if (!sequences->Publish(backlog.front())) break;
      backlog.PopFront();
      tokens -= 1;
    }
  }

  void WriteStatus() {
    status.set_env_steps(runner->env_steps());
    status.set_sequences_sent(static_cast<int64_t>(sequences->sent()));
    status.set_sequences_taken(static_cast<int64_t>(sequences->taken()));
    status.set_sequences_dropped(backlog.dropped());
    status.set_backlog(backlog.size());
    status.set_wall_seconds(Seconds());
    status.set_learner_present(sequences->LearnerPresent());
    status.clear_weights_rejected();
    for (const auto& [reason, count] : weights->rejections().counts()) (*status.mutable_weights_rejected())[reason] = count;
    status.clear_dds_dropped();
    for (const auto& [reason, count] : common::DdsDrops::Counts()) (*status.mutable_dds_dropped())[reason] = count;
    status.clear_progress_rejected();
    for (const auto& [reason, count] : sequences->rejections().counts()) {
      (*status.mutable_progress_rejected())[reason] = count;
    }
    last_status = Clock::now();
    if (status_path.empty()) return;
    std::string error;
    if (!common::WriteJsonFile(status_path, status, &error)) spdlog::warn("{}", error);
  }

  void Housekeeping() {
    if (std::chrono::duration<double>(Clock::now() - last_status).count() < kStatusPeriod) return;
    const bool present = sequences->LearnerPresent();
    if (!present && !warned_absent) {
      spdlog::warn("no learner is taking sequences; acting on with weights v{}, keeping the newest {} sequences",
                   status.weights_version(), config.actor().max_backlog_sequences());
    } else if (present && warned_absent) {
      spdlog::info("a learner is taking sequences again ({} dropped meanwhile)", backlog.dropped());
    }
    warned_absent = !present;
    WriteStatus();
  }
};

DistributedActor::DistributedActor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DistributedActor::~DistributedActor() = default;

std::unique_ptr<DistributedActor> DistributedActor::Create(const proto::ExperimentConfig& config,
                                                           const ActorIdentity& identity,
                                                           const std::string& status_path, std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->identity = identity;
  impl->status_path = status_path;
  impl->status.set_actor_id(identity.actor_id);
  impl->status.set_seconds_to_first_weights(-1);
  const std::string name = "lsnav-actor-" + std::to_string(identity.actor_id);
  impl->participant = common::DdsParticipant::Create(config.transport(), config.experiment_id(), name, error);
  if (impl->participant == nullptr) return nullptr;
  impl->status.set_session(impl->participant->session());
  const common::NetworkLayout layout(config.network());
  impl->weights = common::WeightsSubscriber::Create(impl->participant.get(), layout.hash(), layout.num_floats(), error);
  if (impl->weights == nullptr) return nullptr;
  impl->sequences = common::SequencePublisher::Create(impl->participant.get(), common::SequenceShapeOf(config),
                                                      identity.actor_id, config.actor().max_in_flight_sequences(),
                                                      error);
  if (impl->sequences == nullptr) return nullptr;
  impl->stats = common::EpisodeStatsPublisher::Create(impl->participant.get(), identity.actor_id, error);
  if (impl->stats == nullptr) return nullptr;
  // The map after the transport: discovery and the late-joiner weights arrive while it
  // loads (~0.2 s of a restarted actor's start).
  const auto map = env::NavMap::Load(config.simulator().map(), config, error);
  if (map == nullptr) return nullptr;
  impl->backlog = SequenceBacklog(config.actor().max_backlog_sequences());
  Impl* self = impl.get();
  impl->runner = std::make_unique<EnvRunner>(
      config, map, ActorEpsilons(config.actor(), static_cast<int>(identity.actor_id), identity.num_actors),
      identity.actor_id, config.seed() * 7919 + identity.actor_id,
      [self](common::Sequence&& sequence) { self->backlog.Push(std::move(sequence)); },
      [self](const proto::EpisodeRecord& record, const proto::Trajectory&) {
        self->status.set_episodes(self->status.episodes() + 1);
        self->stats->Publish(record, self->runner->policy_version());
      });
  return std::unique_ptr<DistributedActor>(new DistributedActor(std::move(impl)));
}

bool DistributedActor::Run(const std::atomic<bool>& stop, std::string* error) {
  Impl& a = *impl_;
  const double timeout = a.config.actor().weights_timeout_s();
  while (!a.ApplyNewWeights()) {
    if (stop) return true;
    if (a.Seconds() > timeout) {
      *error = "lsnav-actor: no weights from a learner within " + std::to_string(static_cast<int>(timeout)) +
               " s (actor.weights_timeout_s) on domain " + std::to_string(a.config.transport().domain_id()) +
               ", experiment '" + a.config.experiment_id() + "'; is lsnav-learner running with the same config?";
      a.WriteStatus();
      return false;
    }
    std::this_thread::sleep_for(kPoll);
  }
  spdlog::info("acting with weights v{} after {:.2f} s", a.status.weights_version(), a.Seconds());
  const int64_t pending_limit = a.config.actor().num_envs();
  while (!stop) {
    a.ApplyNewWeights();
    a.runner->Step();
    a.PublishBacklog();
    // Backpressure: wait for the learner rather than run ahead of it.
    while (!stop && a.backlog.size() > pending_limit && a.sequences->LearnerPresent()) {
      std::this_thread::sleep_for(kPoll);
      a.ApplyNewWeights();
      a.PublishBacklog();
      a.Housekeeping();
    }
    // Alone with a full backlog, every step only replaces the oldest sequence: act on
    // at a walking pace instead of burning a core the host may need.
    if (a.backlog.size() >= a.config.actor().max_backlog_sequences() && !a.sequences->LearnerPresent()) {
      std::this_thread::sleep_for(kAlonePause);
    }
    a.Housekeeping();
  }
  if (a.sequences->LearnerPresent() && !a.sequences->Flush(kFlushTimeout)) {
    spdlog::warn("the learner did not acknowledge the last sequences within {} s", kFlushTimeout.count());
  }
  a.WriteStatus();
  return true;
}

proto::ActorStatus DistributedActor::status() const { return impl_->status; }

}  // namespace lsnav::actors
