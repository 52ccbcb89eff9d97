#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors {

struct ActorIdentity {
  uint32_t actor_id = 0;  // 0 .. num_actors - 1; also the actor's rung on the epsilon ladder
  int num_actors = 1;
};

// One lsnav-actor process: num_envs environments stepped with the Eigen policy, their
// sequences published to the learner and their episodes reported, over Fast DDS.
//
// Weights are swapped in only between steps. While the learner is there (matched and
// reporting), sequences go out within the learner's credit and at most
// max_publish_rate_hz, and the environments wait whenever more than num_envs sequences
// are pending: a slow learner slows the actor, as in-process. While no learner is there
// (killed, restarting), the actor acts on with its last weights and keeps the newest
// max_backlog_sequences, dropping the oldest (counted), at a walking pace once the
// backlog is full; a returning learner gets those, and the actor is served again.
class DistributedActor {
 public:
  // `status_path` (may be empty) is rewritten every second with an ActorStatus.
  static std::unique_ptr<DistributedActor> Create(const proto::ExperimentConfig& config, const ActorIdentity& identity,
                                                  const std::string& status_path, std::string* error);
  ~DistributedActor();
  // Waits up to weights_timeout_s for the first weights, then acts until `stop`, then
  // waits (briefly) for the learner to acknowledge what was sent. False with a one-line
  // `error` if no weights came.
  bool Run(const std::atomic<bool>& stop, std::string* error);
  proto::ActorStatus status() const;

 private:
  struct Impl;
  explicit DistributedActor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::actors
