#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "actors/actor/env_runner.h"
#include "actors/actor/experience_sink.h"
#include "actors/actor/sequence_backlog.h"
#include "actors/actor/weights_source.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors {

struct ActorIdentity {
  uint32_t actor_id = 0;  // 0 .. num_actors - 1, or any id when num_actors is 0
  // Actors sharing the epsilon ladder, where actor_id is the rung; 0: not known, and the
  // rungs come from a hash of actor_id (HashedActorEpsilons).
  int num_actors = 1;
};

// The one outer loop of an actor, the same for `lsnav train --inprocess` and lsnav-actor,
// which differ only in the WeightsSource and ExperienceSink they give it.
//
// Weights are swapped in only between steps. While the learner is there, sequences go
// out when it has room and at most max_publish_rate_hz, and the environments wait
// whenever more than num_envs sequences are pending: a slow learner slows the actor.
// While it is not (killed, restarting), the actor acts on with its last weights and keeps
// the newest max_backlog_sequences sequences and kMaxHeldEpisodes episode records,
// dropping the oldest (counted), at a walking pace once the backlog is full; a returning
// learner gets them.
class ActorLoop {
 public:
  // Called on the loop's thread about once a second, at the first weights and at the end.
  using Periodic = std::function<void()>;

  ActorLoop(const proto::ExperimentConfig& config, std::vector<std::shared_ptr<const env::NavMap>> maps,
            const ActorIdentity& identity, WeightsSource* weights, ExperienceSink* sink, Periodic periodic = {});

  // Waits up to actor.weights_timeout_s for the first weights (false and a one-line
  // `error` if none came), acts until `stop`, then waits briefly for the learner to have
  // everything sent.
  bool Run(const std::atomic<bool>& stop, std::string* error);

  // This loop's counters: env steps, episodes, backlog, drops, weights and their latency
  // (the transport's own fields are left to its owner). Thread-safe.
  proto::ActorStatus status() const;
  int64_t env_steps() const { return env_steps_; }
  double Seconds() const;

 private:
  bool ApplyNewWeights();
  void SendPending();
  // Waits for room or, if pacing is what holds sequences back, for the next token.
  void WaitForLearner();
  void Housekeeping(bool force);
  void OnEpisode(const proto::EpisodeRecord& record, const proto::Trajectory& trajectory);

  const proto::ActorOptions options_;
  WeightsSource* const weights_;
  ExperienceSink* const sink_;
  const Periodic periodic_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::unique_ptr<EnvRunner> runner_;
  SequenceBacklog backlog_;
  std::deque<std::pair<proto::EpisodeRecord, proto::Trajectory>> held_episodes_;
  double tokens_;
  std::chrono::steady_clock::time_point last_refill_ = start_;
  std::chrono::steady_clock::time_point last_periodic_ = start_;
  bool warned_absent_ = false;
  std::atomic<int64_t> env_steps_{0};

  mutable std::mutex status_mutex_;  // guards status_ (read by other threads)
  proto::ActorStatus status_;
};

}  // namespace lsnav::actors
