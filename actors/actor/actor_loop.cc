#include "actors/actor/actor_loop.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "actors/actor/exploration.h"
#include "common/math/wall_clock.h"

namespace lsnav::actors {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPeriod = 1.0;                            // seconds between Periodic calls
constexpr auto kWaitSlice = std::chrono::milliseconds(50);  // waits end this often to look at weights and stop
constexpr size_t kLatencySamples = 1000;
constexpr double kPublishBurst = 8;  // sequences the pacing lets out at once
constexpr auto kFlushTimeout = std::chrono::seconds(3);
constexpr auto kAlonePause = std::chrono::milliseconds(20);
constexpr size_t kMaxHeldEpisodes = 4096;  // records kept while no learner is there, without trajectories

}  // namespace

ActorLoop::ActorLoop(const proto::ExperimentConfig& config, std::vector<std::shared_ptr<const env::NavMap>> maps,
                     const ActorIdentity& identity, WeightsSource* weights, ExperienceSink* sink, Periodic periodic)
    : options_(config.actor()),
      weights_(weights),
      sink_(sink),
      periodic_(std::move(periodic)),
      backlog_(config.actor().max_backlog_sequences()),
      tokens_(kPublishBurst) {
  status_.set_actor_id(identity.actor_id);
  status_.set_seconds_to_first_weights(-1);
  runner_ = std::make_unique<EnvRunner>(
      config, std::move(maps),
      identity.num_actors > 0 ? ActorEpsilons(options_, static_cast<int>(identity.actor_id), identity.num_actors)
                              : HashedActorEpsilons(options_, identity.actor_id),
      identity.actor_id, config.seed() * 7919 + identity.actor_id,
      [this](common::Sequence&& sequence) { backlog_.Push(std::move(sequence)); },
      [this](const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) { OnEpisode(record, trajectory); });
  status_.set_ready_at(common::WallClockSeconds());
}

double ActorLoop::Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

bool ActorLoop::ApplyNewWeights() {
  common::PolicyWeights received;
  if (!weights_->TakeNewer(&received)) return false;
  runner_->SetWeights(received.version, received.values);
  const double now = common::WallClockSeconds();
  bool first = false;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.set_weights_version(received.version);
    status_.set_weights_applied(status_.weights_applied() + 1);
    status_.set_weights_applied_at(now);
    // The first weights were published before this actor joined (it got them as a late
    // joiner), so their age is not a propagation latency.
    if (status_.weights_applied() > 1) {
      auto* latency = status_.mutable_weights_latency_ms();
      if (latency->size() >= static_cast<int>(kLatencySamples)) latency->erase(latency->begin());
      status_.add_weights_latency_ms(now * 1e3 - received.publish_time_ns * 1e-6);
    }
    if (status_.seconds_to_first_weights() < 0) {
      status_.set_seconds_to_first_weights(Seconds());
      first = true;
    }
  }
  if (first) Housekeeping(true);  // at once: a restarted actor's start-up is measured from this
  return true;
}

void ActorLoop::OnEpisode(const proto::EpisodeRecord& record, const proto::Trajectory& trajectory) {
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.set_episodes(status_.episodes() + 1);
  }
  // Oldest first: a record must not overtake those held before it.
  if (held_episodes_.empty() && sink_->SendEpisode(record, trajectory)) return;
  if (held_episodes_.size() >= kMaxHeldEpisodes) {
    held_episodes_.pop_front();
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.set_episodes_dropped(status_.episodes_dropped() + 1);
  }
  held_episodes_.emplace_back(record, proto::Trajectory());
}

void ActorLoop::SendPending() {
  while (!held_episodes_.empty() && sink_->SendEpisode(held_episodes_.front().first, held_episodes_.front().second)) {
    held_episodes_.pop_front();
  }
  const auto now = Clock::now();
  tokens_ = std::min(kPublishBurst,
                     tokens_ + options_.max_publish_rate_hz() * std::chrono::duration<double>(now - last_refill_).count());
  last_refill_ = now;
  while (!backlog_.empty() && tokens_ >= 1 && sink_->HasRoom()) {
    if (!sink_->Send(backlog_.front())) break;
    backlog_.PopFront();
    tokens_ -= 1;
  }
}

void ActorLoop::WaitForLearner() {
  if (tokens_ < 1) {
    std::this_thread::sleep_for(std::chrono::duration<double>((1 - tokens_) / options_.max_publish_rate_hz()));
  } else {
    sink_->WaitForRoom(kWaitSlice);
  }
}

void ActorLoop::Housekeeping(bool force) {
  if (!force && std::chrono::duration<double>(Clock::now() - last_periodic_).count() < kPeriod) return;
  last_periodic_ = Clock::now();
  const bool present = sink_->LearnerPresent();
  if (force) {
    // Out of turn (first weights, the end): no news about the learner.
  } else if (!present && !warned_absent_) {
    spdlog::warn("no learner is taking sequences; acting on with weights v{}, keeping the newest {} sequences",
                 runner_->policy_version(), options_.max_backlog_sequences());
  } else if (present && warned_absent_) {
    spdlog::info("a learner is taking sequences again ({} dropped meanwhile)", backlog_.dropped());
  }
  if (!force) warned_absent_ = !present;
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    status_.set_env_steps(env_steps_);
    status_.set_sequences_dropped(backlog_.dropped());
    status_.set_backlog(backlog_.size());
    status_.set_episodes_held(static_cast<int64_t>(held_episodes_.size()));
    status_.set_wall_seconds(Seconds());
    status_.set_learner_present(present);
  }
  if (periodic_) periodic_();
}

bool ActorLoop::Run(const std::atomic<bool>& stop, std::string* error) {
  const double timeout = options_.weights_timeout_s();
  while (!ApplyNewWeights()) {
    if (stop) return true;
    if (Seconds() > timeout) {
      *error = "actor: no weights from a learner within " + std::to_string(static_cast<int>(timeout)) +
               " s (actor.weights_timeout_s)";
      Housekeeping(true);
      return false;
    }
    weights_->WaitForNewer(kWaitSlice);
  }
  spdlog::info("acting with weights v{} after {:.2f} s", runner_->policy_version(), Seconds());
  const int64_t pending_limit = options_.num_envs();
  while (!stop) {
    ApplyNewWeights();
    runner_->Step();
    env_steps_ = runner_->env_steps();
    SendPending();
    // Backpressure: wait for the learner rather than run ahead of it.
    while (!stop && backlog_.size() > pending_limit && sink_->LearnerPresent()) {
      WaitForLearner();
      ApplyNewWeights();
      SendPending();
      Housekeeping(false);
    }
    // Alone with a full backlog, every step only replaces the oldest sequence: act on
    // at a walking pace instead of burning a core the host may need.
    if (backlog_.size() >= options_.max_backlog_sequences() && !sink_->LearnerPresent()) {
      std::this_thread::sleep_for(kAlonePause);
    }
    Housekeeping(false);
  }
  if (sink_->LearnerPresent()) {
    // Everything made goes out, paced as ever: one SendPending can leave up to twice
    // num_envs behind when the publish tokens have run out.
    const auto deadline = Clock::now() + kFlushTimeout;
    SendPending();
    while (!backlog_.empty() && sink_->LearnerPresent() && Clock::now() < deadline) {
      WaitForLearner();
      SendPending();
    }
    if (!sink_->Flush(kFlushTimeout)) {
      spdlog::warn("the learner did not take the last sequences within {} s", kFlushTimeout.count());
    }
  }
  // The learner had its final weights acknowledged before it let the actors stop: the
  // last report names the policy the learner ended with.
  ApplyNewWeights();
  Housekeeping(true);
  return true;
}

proto::ActorStatus ActorLoop::status() const {
  std::lock_guard<std::mutex> lock(status_mutex_);
  return status_;
}

}  // namespace lsnav::actors
