#include "learner/distributed_learner.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <type_traits>
#include <thread>

#include "common/cli/json_output.h"
#include "common/math/wall_clock.h"
#include "common/nn/network_layout.h"
#include "common/transport/actor_report_channel.h"
#include "common/transport/dds_drops.h"
#include "common/transport/episode_stats_channel.h"
#include "common/transport/sequence_channel.h"
#include "common/transport/weights_channel.h"

namespace lsnav::learner {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kTake = std::chrono::milliseconds(100);
constexpr auto kLastTake = std::chrono::milliseconds(20);  // a reader quiet this long at the end is empty
// Actors that are still running (not stopped by a launcher) keep the reader busy: the
// last take ends after this even if it never goes quiet.
constexpr auto kLastTakeLimit = std::chrono::seconds(1);
// The final weights reach every actor before it is told to stop, so that it ends on them.
constexpr auto kFinalWeightsWait = std::chrono::seconds(2);
constexpr size_t kMaxPendingEpisodes = 4096;
constexpr auto kMaxEpisodeWait = std::chrono::seconds(60);

template <typename Key, typename Map>
void CopyCounts(const std::map<Key, int64_t>& from, Map* to) {
  for (const auto& [key, count] : from) {
    if constexpr (std::is_same_v<Key, std::string>) {
      (*to)[key] = count;
    } else {
      (*to)[std::to_string(key)] = count;  // actor ids, as JSON object keys
    }
  }
}

}  // namespace

struct DistributedLearner::Impl {
  proto::ExperimentConfig config;
  // Episode records count only once their session has sent a sequence that was taken.
  // Declared before `stats`, whose listener adds to them, so that they outlive it.
  common::PendingEpisodes pending{kMaxPendingEpisodes, kMaxEpisodeWait};
  std::atomic<int64_t> unattributed{0};
  std::unique_ptr<common::DdsParticipant> participant;
  std::unique_ptr<common::WeightsPublisher> weights;
  std::unique_ptr<common::SequenceSubscriber> sequences;
  std::unique_ptr<common::EpisodeStatsSubscriber> stats;
  std::unique_ptr<common::ActorReportSubscriber> reports;
  std::unique_ptr<TrainingRun> run;
  std::thread ingest;
  std::atomic<bool> ingest_finishing{false};  // take what the reader holds, then end
  std::atomic<bool> ingest_done{false};
  std::atomic<double> weights_published_at{0};
  std::atomic<proto::LearnerStatus::State> state{proto::LearnerStatus::TRAINING};

  void ReleaseEpisodes() {
    unattributed += pending.Release(
        [this](const common::EpisodeOrigin& o) { return sequences->Vouches(o.actor_id, o.session, o.participant); },
        [this](const common::EpisodeOrigin&, const proto::EpisodeRecord& r) { run->AddEpisode(r); }, Clock::now());
  }

  std::map<std::string, int64_t> StatsRejections() const {
    std::map<std::string, int64_t> counts = stats->rejections().counts();
    if (unattributed > 0) counts["unattributed"] = unattributed;
    return counts;
  }
  Clock::time_point start = Clock::now();

  void Ingest() {
    common::Sequence sequence;
    std::optional<Clock::time_point> finish_by;
    while (!ingest_done) {
      const bool finishing = ingest_finishing;
      if (finishing && !finish_by) finish_by = Clock::now() + kLastTakeLimit;
      if (finishing && Clock::now() >= *finish_by) return;
      if (!sequences->Take(finishing ? kLastTake : kTake, &sequence)) {
        if (finishing) return;  // the reader is empty
        continue;
      }
      // After training stops Insert fails at once: the sequence is counted, not stored.
      while (!ingest_done && !run->Insert(sequence, kTake) && !run->stopped()) sequences->KeepAlive();
    }
  }

  // What the actors say they sent, by actor id and by "id/session": only sessions whose
  // sequences this learner took from the same participant count, so that nobody can
  // report for an actor it is not.
  void ReportedSent(google::protobuf::Map<std::string, int64_t>* by_id,
                    google::protobuf::Map<std::string, int64_t>* by_session) const {
    for (const auto& [key, report] : reports->Latest()) {
      if (!sequences->Vouches(report.actor_id, report.session, report.participant)) continue;
      (*by_id)[std::to_string(report.actor_id)] += report.sequences_sent;
      if (by_session == nullptr) continue;
      (*by_session)[std::to_string(key.first) + "/" + std::to_string(key.second)] = report.sequences_sent;
    }
  }

  int64_t Received() const {
    int64_t total = 0;
    for (const auto& [actor, count] : sequences->received()) total += count;
    return total;
  }

  void WriteStatus() {
    proto::LearnerStatus status;
    status.set_state(state);
    status.set_updates(run->updates());
    status.set_weights_version(run->weights_version());
    status.set_episodes(run->episodes());
    CopyCounts(sequences->received(), status.mutable_sequences_received());
    CopyCounts(sequences->rejections().counts(), status.mutable_sequences_rejected());
    CopyCounts(StatsRejections(), status.mutable_episode_stats_rejected());
    CopyCounts(common::DdsDrops::Counts(), status.mutable_dds_dropped());
    ReportedSent(status.mutable_sequences_sent(), nullptr);
    CopyCounts(reports->rejections().counts(), status.mutable_actor_reports_rejected());
    status.set_wall_seconds(run->seconds());
    status.set_success_rate_last_100(run->success_rate());
    status.set_weights_published_at(weights_published_at);
    status.set_skipped_updates(run->skipped_updates());
    status.set_weights_withheld(run->weights_withheld());
    std::string error;
    if (!common::WriteJsonFile(run->out_dir() + "/status.json", status, &error)) spdlog::warn("{}", error);
  }
};

DistributedLearner::DistributedLearner(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

DistributedLearner::~DistributedLearner() {
  impl_->ingest_done = true;
  if (impl_->ingest.joinable()) impl_->ingest.join();
}

std::unique_ptr<DistributedLearner> DistributedLearner::Create(const proto::ExperimentConfig& config,
                                                               const std::string& out_dir, bool resume,
                                                               std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->participant = common::DdsParticipant::Create(config.transport(), config.experiment_id(), "lsnav-learner", error);
  if (impl->participant == nullptr) return nullptr;
  const common::NetworkLayout layout(config.network());
  impl->weights = common::WeightsPublisher::Create(impl->participant.get(), layout.hash(), error);
  if (impl->weights == nullptr) return nullptr;
  Impl* self = impl.get();
  impl->run = TrainingRun::Open(
      config, out_dir, resume,
      [self](uint64_t version, const std::vector<float>& w) {
        if (!self->weights->Publish(version, w)) spdlog::warn("weights v{} were not published", version);
        self->weights_published_at = common::WallClockSeconds();
      },
      error);
  if (impl->run == nullptr) return nullptr;
  impl->sequences = common::SequenceSubscriber::Create(impl->participant.get(), common::SequenceShapeOf(config), error);
  if (impl->sequences == nullptr) return nullptr;
  impl->stats = common::EpisodeStatsSubscriber::Create(
      impl->participant.get(), common::EpisodeLimitsOf(config),
      [self](const common::EpisodeOrigin& origin, const proto::EpisodeRecord& record) {
        if (!self->pending.Add(origin, record, Clock::now())) ++self->unattributed;
      },
      error);
  if (impl->stats == nullptr) return nullptr;
  impl->reports = common::ActorReportSubscriber::Create(impl->participant.get(), error);
  if (impl->reports == nullptr) return nullptr;
  if (resume) spdlog::info("resumed {} at update {}", out_dir, impl->run->updates());
  return std::unique_ptr<DistributedLearner>(new DistributedLearner(std::move(impl)));
}

bool DistributedLearner::Run(const TrainingBudget& budget, const std::atomic<int>& signals, double drain_timeout_s,
                             const StateSink& on_state, proto::TrainingSummary* summary, std::string* error) {
  Impl& l = *impl_;
  l.start = Clock::now();
  l.run->Start();
  l.ingest = std::thread([&l] { l.Ingest(); });
  std::atomic<bool> stop{false};
  std::thread watcher([&] {
    auto next_status = Clock::now();
    while (!stop) {
      if (signals > 0 && l.state == proto::LearnerStatus::TRAINING) stop = true;
      l.ReleaseEpisodes();
      if (Clock::now() >= next_status) {
        l.WriteStatus();
        next_status += std::chrono::seconds(1);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  l.run->RunUntil(budget, stop, [&] {
    const double seconds = std::chrono::duration<double>(Clock::now() - l.start).count();
    return fmt::format("sequences {} ({:.0f}/s)  rejected {}  weights v{} to {} actors", l.Received(),
                       l.Received() / seconds, l.sequences->rejections().total(), l.run->weights_version(),
                       l.weights->matched());
  });
  stop = true;
  watcher.join();
  l.run->Stop();
  if (!l.weights->Flush(kFinalWeightsWait)) {
    spdlog::warn("not every actor acknowledged the final weights v{} within {} s", l.run->weights_version(),
                 kFinalWeightsWait.count());
  }
  l.state = proto::LearnerStatus::DRAINING;
  l.WriteStatus();
  if (on_state) on_state(l.state);
  const int signals_at_drain = signals;
  spdlog::info("training stopped at update {}; taking the actors' last sequences", l.run->updates());
  const auto drain_end = Clock::now() + std::chrono::duration<double>(drain_timeout_s);
  while (signals == signals_at_drain && Clock::now() < drain_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Whatever is still in the reader was acknowledged to an actor: count it too.
  l.ingest_finishing = true;
  l.ingest.join();
  l.ReleaseEpisodes();
  l.state = proto::LearnerStatus::DONE;
  l.WriteStatus();
  if (on_state) on_state(l.state);
  if (!l.run->Finish(summary, error)) return false;
  CopyCounts(l.sequences->received(), summary->mutable_sequences_received());
  for (const auto& [key, count] : l.sequences->received_by_session()) {
    (*summary->mutable_sequences_received_by_session())[std::to_string(key.first) + "/" + std::to_string(key.second)] =
        count;
  }
  CopyCounts(l.sequences->rejections().counts(), summary->mutable_sequences_rejected());
  CopyCounts(l.StatsRejections(), summary->mutable_episode_stats_rejected());
  CopyCounts(common::DdsDrops::Counts(), summary->mutable_dds_dropped());
  l.ReportedSent(summary->mutable_sequences_sent(), summary->mutable_sequences_sent_by_session());
  CopyCounts(l.reports->rejections().counts(), summary->mutable_actor_reports_rejected());
  return l.run->WriteSummary(*summary, error);
}

}  // namespace lsnav::learner
