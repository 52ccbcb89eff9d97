#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "actors/actor/actor_loop.h"
#include "lsnav/proto/config.pb.h"
#include "lsnav/proto/episode.pb.h"

namespace lsnav::actors {

// One lsnav-actor process: an ActorLoop whose weights come from, and whose experience
// goes to, the learner over Fast DDS. "The learner is there" means its sequence reader is
// matched and it has reported ingest progress within the last two seconds; "room" is its
// credit (common/transport/sequence_channel.h).
class DistributedActor {
 public:
  // `status_path` (may be empty) is rewritten every second with an ActorStatus.
  static std::unique_ptr<DistributedActor> Create(const proto::ExperimentConfig& config, const ActorIdentity& identity,
                                                  const std::string& status_path, std::string* error);
  ~DistributedActor();
  // ActorLoop::Run; a missing learner's error names the domain and experiment.
  bool Run(const std::atomic<bool>& stop, std::string* error);
  proto::ActorStatus status() const;

 private:
  struct Impl;
  explicit DistributedActor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace lsnav::actors
